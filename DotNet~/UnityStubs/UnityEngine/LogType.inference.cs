namespace UnityEngine
{
    public enum LogType
    {
        Error = 0,
    }
}
