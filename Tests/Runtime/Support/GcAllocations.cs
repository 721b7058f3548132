using System;
using UnityEngine.Profiling;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>
    /// Counts managed allocations on this thread with the profiler's <c>GC.Alloc</c> marker, the way the Test
    /// Framework's <c>AllocatingGCMemory</c> constraint does, but summed over several separately measured calls so
    /// that the untimed work between them (feeding fake devices) is not counted.
    /// </summary>
    sealed class GcAllocations
    {
        readonly Recorder _recorder = Recorder.Get("GC.Alloc");

        public int Count { get; private set; }

        public GcAllocations()
        {
            _recorder.enabled = false;
            _recorder.FilterToCurrentThread();
        }

        public void Measure(Action action)
        {
            _recorder.enabled = true;
            try { action(); }
            finally
            {
                _recorder.enabled = false;
                _recorder.CollectFromAllThreads();
            }
            Count += _recorder.sampleBlockCount;
        }
    }
}
