namespace Unity.Burst
{
    public enum FloatPrecision
    {
        Standard = 0,
    }
}
