namespace Unity.Burst
{
    public enum FloatMode
    {
        Strict = 1,
    }
}
