using System;

namespace UnityEngine.Profiling
{
    public sealed partial class Recorder
    {
        public bool enabled { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public int sampleBlockCount => throw new NotSupportedException();

        public static Recorder Get(string samplerName) => throw new NotSupportedException();
        public void FilterToCurrentThread() => throw new NotSupportedException();
        public void CollectFromAllThreads() => throw new NotSupportedException();
    }
}
