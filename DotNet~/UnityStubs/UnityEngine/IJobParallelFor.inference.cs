namespace Unity.Jobs
{
    public partial interface IJobParallelFor
    {
        void Execute(int index);
    }
}
