using System;
using System.Runtime.InteropServices;

namespace EgoMDM.Cli
{
    /// <summary>
    /// CPU time of the calling thread (Linux: clock_gettime(CLOCK_THREAD_CPUTIME_ID)): what a frame cost the core it
    /// ran on, without the time the thread waited for a core. On a machine shared with other work the wall clock
    /// of a frame includes those waits; the two side by side say how much of a figure is load. NaN elsewhere.
    /// </summary>
    static class ThreadCpuClock
    {
        const int ClockThreadCpuTimeId = 3;

        [StructLayout(LayoutKind.Sequential)]
        struct Timespec
        {
            public long seconds;
            public long nanoseconds;
        }

        [DllImport("libc", EntryPoint = "clock_gettime")]
        static extern int ClockGetTime(int clock, out Timespec time);

        static readonly bool s_Available = Probe();

        static bool Probe()
        {
            if (!RuntimeInformation.IsOSPlatform(OSPlatform.Linux)) return false;
            try { return ClockGetTime(ClockThreadCpuTimeId, out _) == 0; }
            catch (Exception e) when (e is DllNotFoundException || e is EntryPointNotFoundException) { return false; }
        }

        /// <summary>Milliseconds of CPU time this thread has used (NaN when the platform does not say).</summary>
        public static double NowMs()
        {
            if (!s_Available || ClockGetTime(ClockThreadCpuTimeId, out Timespec t) != 0) return double.NaN;
            return t.seconds * 1000.0 + t.nanoseconds / 1e6;
        }
    }
}
