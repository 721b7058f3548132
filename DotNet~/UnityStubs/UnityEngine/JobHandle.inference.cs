namespace Unity.Jobs
{
    public partial struct JobHandle
    {
        public void Complete() { }
        public static void ScheduleBatchedJobs() { }
    }
}
