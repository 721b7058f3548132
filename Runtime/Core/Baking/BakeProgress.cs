using System;
using System.Threading;

namespace EgoMDM.Core
{
    /// <summary>
    /// Progress and cancellation of a bake, checked every <see cref="Interval"/> frames: the editor's cancelable
    /// progress bar calls back with 0..1 and cancels through the token (the bake then throws
    /// OperationCanceledException and writes nothing).
    /// </summary>
    public readonly struct BakeProgress
    {
        public const int Interval = 64;

        readonly CancellationToken _cancel;
        readonly Action<float> _report;

        public BakeProgress(CancellationToken cancel, Action<float> report)
        {
            _cancel = cancel;
            _report = report;
        }

        /// <summary>Reports frame <paramref name="done"/> of <paramref name="total"/> on every interval and at the end, and throws if cancelled.</summary>
        public void At(int done, int total)
        {
            if (done % Interval != 0 && done != total) return;
            _cancel.ThrowIfCancellationRequested();
            _report?.Invoke(total > 0 ? Math.Min(1f, (float)done / total) : 1f);
        }
    }
}
