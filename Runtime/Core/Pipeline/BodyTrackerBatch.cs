using System;
using System.Diagnostics;

namespace EgoMDM.Core
{
    /// <summary>
    /// Many avatars on one <see cref="IBatchedMotionModel"/>: each slot holds an ordinary <see cref="BodyTracker"/>
    /// (devices in, poses out, deferred decode, exactly as alone), and <see cref="Update(double)"/> runs every
    /// avatar's signals, then ONE batched recurrent step and K batched DDIM steps over all avatars whose tick is
    /// due, then each avatar's foot plant and decode (or decode request); avatars with several ticks due (catch-up)
    /// take part in as many rounds. Each avatar's recurrent state and noise stream stay its own, so the poses are
    /// those of running the avatar alone with the same seed (up to the backend's batched arithmetic).
    /// <para>Avatars <see cref="Join"/> and <see cref="Leave"/> at any frame: a slot's rows are packed anew every
    /// round, so the others' state is not touched, and a reused slot gets a fresh tracker (zero state, the noise
    /// stream at its seed). Arrays grow at a join beyond the capacity, never in <see cref="Update(double)"/>, which
    /// allocates nothing. Main thread only.</para>
    /// <para>Rows sharing the same sampling steps K run as one batch; avatars with another K (set on their tracker)
    /// form a batch of their own in the same round.</para>
    /// </summary>
    public sealed class BodyTrackerBatch
    {
        readonly IBatchedMotionModel _model;
        readonly BatchedModelRow _row;
        readonly MotionModelInfo _info;
        BodyTracker[] _slots = Array.Empty<BodyTracker>();
        double[] _now = Array.Empty<double>();
        int[] _ran = Array.Empty<int>(), _rows = Array.Empty<int>();
        bool[] _going = Array.Empty<bool>();
        float[] _cond = Array.Empty<float>(), _state = Array.Empty<float>(), _nextState = Array.Empty<float>();
        float[] _context = Array.Empty<float>(), _x = Array.Empty<float>(), _x0 = Array.Empty<float>();
        int _count;

        /// <summary>Refuses (ArgumentException) a model whose sizes do not fit the pipeline, as
        /// <see cref="BodyTracker"/>'s constructor does.</summary>
        public BodyTrackerBatch(IBatchedMotionModel model, MotionModelInfo info, int capacity = 4)
        {
            _model = model ?? throw new ArgumentNullException(nameof(model));
            MotionSampler.Validate(model.InputSize, model.StateSize, model.ContextSize, model.ContextSize, model.SampleSize, info);
            _info = info;
            _row = new BatchedModelRow(model);
            Grow(Math.Max(1, capacity));
        }

        public IBatchedMotionModel Model => _model;
        /// <summary>Slots allocated (active or free).</summary>
        public int Capacity => _slots.Length;
        /// <summary>Avatars taking part.</summary>
        public int Count => _count;
        /// <summary>Slots whose avatar needed the model in the last <see cref="Update(double)"/>'s rounds, summed.</summary>
        public int LastRows { get; private set; }
        /// <summary>Batched rounds of the last <see cref="Update(double)"/> (one per tick of the most behind avatar).</summary>
        public int LastRounds { get; private set; }

        public bool IsActive(int slot) => (uint)slot < (uint)_slots.Length && _slots[slot] != null;

        /// <summary>The avatar in <paramref name="slot"/> (null for a free slot): feed it samples, read its poses.</summary>
        public BodyTracker this[int slot] => (uint)slot < (uint)_slots.Length ? _slots[slot] : null;

        /// <summary>
        /// A new avatar in the lowest free slot, with a fresh tracker (zero recurrent state, the noise stream of
        /// <c>settings.noiseSeed</c>); returns the slot. Allocates (the tracker; the batch's arrays when full).
        /// </summary>
        public int Join(in BodyTrackerSettings settings)
        {
            var tracker = new BodyTracker(_row, _row, _info, settings);
            int slot = Array.IndexOf(_slots, null);
            if (slot < 0)
            {
                slot = _slots.Length;
                Grow(_slots.Length * 2);
            }
            _slots[slot] = tracker;
            _now[slot] = double.NaN;
            _count++;
            return slot;
        }

        /// <summary>Removes the avatar of <paramref name="slot"/>; false when the slot is free. The others are not
        /// touched.</summary>
        public bool Leave(int slot)
        {
            if (!IsActive(slot)) return false;
            _slots[slot] = null;
            _count--;
            return true;
        }

        /// <summary>Runs every avatar's ticks due at <paramref name="now"/>; returns the ticks run over all avatars.</summary>
        public int Update(double now)
        {
            for (int s = 0; s < _slots.Length; s++) _now[s] = now;
            return Run();
        }

        /// <summary>As <see cref="Update(double)"/>, each slot at its own time (<paramref name="now"/>[slot]; a slot
        /// beyond the span, or at NaN, runs no tick).</summary>
        public int Update(ReadOnlySpan<double> now)
        {
            for (int s = 0; s < _slots.Length; s++) _now[s] = s < now.Length ? now[s] : double.NaN;
            return Run();
        }

        int Run()
        {
            int ticks = 0, rounds = 0, rowsTotal = 0;
            for (int s = 0; s < _slots.Length; s++)
            {
                _ran[s] = 0;
                _going[s] = _slots[s] != null && _slots[s].BeginUpdate(_now[s]);
            }
            while (true)
            {
                int rows = 0;
                for (int s = 0; s < _slots.Length; s++)
                {
                    if (!_going[s]) continue;
                    BodyTracker tracker = _slots[s];
                    bool waiting = false;
                    // Held ticks (no head) finish at once; the first tick that needs the model waits for the batch.
                    while (tracker.BeginTick(_now[s], _ran[s]))
                    {
                        _ran[s]++;
                        ticks++;
                        if (tracker.TickNeedsModel) { waiting = true; break; }
                    }
                    if (waiting) _rows[rows++] = s;
                    else _going[s] = false;
                }
                if (rows == 0) break;
                RunModel(rows);
                rounds++;
                rowsTotal += rows;
            }
            LastRounds = rounds;
            LastRows = rowsTotal;
            return ticks;
        }

        /// <summary>One batched recurrent step and K batched DDIM steps over the waiting slots in _rows, then each
        /// avatar's end of tick.</summary>
        void RunModel(int rows)
        {
            int inW = _model.InputSize, stW = _model.StateSize, ctxW = _model.ContextSize, xW = _model.SampleSize;
            SortRowsBySteps(rows);
            long t0 = Stopwatch.GetTimestamp();
            for (int r = 0; r < rows; r++)
            {
                BodyTracker tracker = _slots[_rows[r]];
                tracker.ModelCondition.CopyTo(_cond.AsSpan(r * inW, inW));
                tracker.Sampler.State.CopyTo(_state.AsSpan(r * stW, stW));
            }
            BatchedCalls.Step(_model, rows, _cond, _state, _nextState, _context);
            for (int r = 0; r < rows; r++)
            {
                MotionSampler sampler = _slots[_rows[r]].Sampler;
                sampler.AcceptEncoderOutput(_nextState.AsSpan(r * stW, stW), _context.AsSpan(r * ctxW, ctxW));
                sampler.DrawInitialNoise(_x.AsSpan(r * xW, xW));
            }
            long t1 = Stopwatch.GetTimestamp();
            if (_info.Mode == MotionModelMode.Regression)
                DdimSampler.RegressBatch(_model, rows, _context, _x, _x0);
            else
            {
                // One DDIM run per group of rows with the same K (normally a single group).
                for (int start = 0; start < rows;)
                {
                    MotionSampler first = _slots[_rows[start]].Sampler;
                    int end = start + 1;
                    while (end < rows && _slots[_rows[end]].Sampler.SamplingSteps == first.SamplingSteps) end++;
                    DdimSampler.SampleBatch(_model, first.Schedule, first.SamplingSteps, end - start,
                        _context.AsSpan(start * ctxW), _x.AsSpan(start * xW), _x0.AsSpan(start * xW));
                    start = end;
                }
            }
            long t2 = Stopwatch.GetTimestamp();
            // Each avatar is charged its share of the batch's model time.
            long encoder = (t1 - t0) / rows, denoiser = (t2 - t1) / rows;
            for (int r = 0; r < rows; r++)
            {
                BodyTracker tracker = _slots[_rows[r]];
                MotionSampler sampler = tracker.Sampler;
                sampler.Finish(_x0.AsSpan(r * xW, xW), tracker.ModelSample);
                sampler.LastEncoderTicks = encoder;
                sampler.LastDenoiserTicks = denoiser;
                tracker.EndTick();
            }
        }

        /// <summary>Stable insertion sort of the waiting slots by K, so rows of one K are contiguous (a no-op pass
        /// when every avatar has the same K).</summary>
        void SortRowsBySteps(int rows)
        {
            for (int i = 1; i < rows; i++)
            {
                int slot = _rows[i], k = _slots[slot].Sampler.SamplingSteps, j = i - 1;
                while (j >= 0 && _slots[_rows[j]].Sampler.SamplingSteps > k)
                {
                    _rows[j + 1] = _rows[j];
                    j--;
                }
                _rows[j + 1] = slot;
            }
        }

        void Grow(int capacity)
        {
            Array.Resize(ref _slots, capacity);
            Array.Resize(ref _now, capacity);
            _ran = new int[capacity];
            _rows = new int[capacity];
            _going = new bool[capacity];
            _cond = new float[capacity * _model.InputSize];
            _state = new float[capacity * _model.StateSize];
            _nextState = new float[capacity * _model.StateSize];
            _context = new float[capacity * _model.ContextSize];
            _x = new float[capacity * _model.SampleSize];
            _x0 = new float[capacity * _model.SampleSize];
        }
    }
}
