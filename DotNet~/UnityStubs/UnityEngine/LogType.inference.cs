namespace UnityEngine
{
    public enum LogType
    {
        Error = 0,
        Warning = 2,
    }
}
