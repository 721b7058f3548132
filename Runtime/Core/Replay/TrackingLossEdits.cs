using System;
using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>
    /// Edits that switch a controller off over ranges of a replay's frames, as if its tracking had been lost there:
    /// the replay clears the tracked flag of every sample of that controller that falls on a lost frame (the frame
    /// nearest the sample's time). Per controller the ranges are kept sorted and disjoint: a range that overlaps or
    /// touches another is merged with it. <see cref="Version"/> changes with every edit that changes something, so
    /// a replay knows when its cached frames are stale.
    /// </summary>
    public sealed class TrackingLossEdits
    {
        readonly List<FrameRange> _left = new List<FrameRange>(), _right = new List<FrameRange>();

        /// <summary>Bumped by every edit that changed a range.</summary>
        public int Version { get; private set; }

        public int Count => _left.Count + _right.Count;

        /// <summary>The controller's lost ranges, sorted and disjoint.</summary>
        public IReadOnlyList<FrameRange> RangesOf(Device controller) => List(controller);

        /// <summary>Switches the controller off over the range, merged with the ranges it overlaps or touches.</summary>
        public void Add(Device controller, FrameRange range)
        {
            List<FrameRange> list = List(controller);
            int start = range.Start, end = range.End;
            int i = 0;
            while (i < list.Count && list[i].End < start) i++;
            int first = i;
            while (i < list.Count && list[i].Start <= end)
            {
                start = Math.Min(start, list[i].Start);
                end = Math.Max(end, list[i].End);
                i++;
            }
            if (i - first == 1 && list[first].Start == start && list[first].End == end) return; // already lost there
            list.RemoveRange(first, i - first);
            list.Insert(first, new FrameRange(start, end));
            Version++;
        }

        /// <summary>Switches the controller back on over the range (cutting the ranges it overlaps).</summary>
        public void Remove(Device controller, FrameRange range)
        {
            List<FrameRange> list = List(controller);
            bool changed = false;
            for (int i = list.Count - 1; i >= 0; i--)
            {
                FrameRange r = list[i];
                if (!r.Overlaps(range)) continue;
                list.RemoveAt(i);
                if (r.End > range.End) list.Insert(i, new FrameRange(range.End, r.End));
                if (r.Start < range.Start) list.Insert(i, new FrameRange(r.Start, range.Start));
                changed = true;
            }
            if (changed) Version++;
        }

        public void Clear(Device controller)
        {
            List<FrameRange> list = List(controller);
            if (list.Count == 0) return;
            list.Clear();
            Version++;
        }

        public void Clear()
        {
            if (Count == 0) return;
            _left.Clear();
            _right.Clear();
            Version++;
        }

        /// <summary>Whether the edits switch the controller off at the frame (false for the head).</summary>
        public bool IsLost(Device controller, int frame)
        {
            if (controller == Device.Head) return false;
            List<FrameRange> list = List(controller);
            int lo = 0, hi = list.Count - 1;
            while (lo <= hi)
            {
                int mid = (lo + hi) >> 1;
                if (frame < list[mid].Start) hi = mid - 1;
                else if (frame >= list[mid].End) lo = mid + 1;
                else return true;
            }
            return false;
        }

        /// <summary>Clears <paramref name="tracked"/>[f] on every lost frame f of the controller (frames past the span ignored).</summary>
        public void ApplyTo(Device controller, Span<bool> tracked)
        {
            if (controller == Device.Head) return;
            foreach (FrameRange r in List(controller))
            {
                int end = Math.Min(r.End, tracked.Length);
                for (int f = r.Start; f < end; f++) tracked[f] = false;
            }
        }

        List<FrameRange> List(Device controller)
        {
            switch (controller)
            {
                case Device.LeftController: return _left;
                case Device.RightController: return _right;
                default: throw new ArgumentException("only a controller's tracking can be switched off (the head's cannot: the body follows it)", nameof(controller));
            }
        }
    }
}
