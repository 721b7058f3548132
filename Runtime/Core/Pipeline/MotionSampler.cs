using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The model half of a tick: condition -> recurrent step -> K DDIM steps (or one regression call) -> the
    /// de-normalised 125-float sample. Owns the recurrent state and the noise stream, so a sequence of ticks
    /// reproduces the trainer's predict_sequence exactly (noise from one continuing <see cref="Pcg32"/>,
    /// frame after frame, made temporally coherent by <see cref="NoiseRefresh"/>: model.md).
    /// Every buffer is allocated once here; <see cref="Step"/> allocates nothing.
    /// </summary>
    internal sealed class MotionSampler
    {
        readonly IRecurrentEncoder _encoder;
        readonly IDenoiser _denoiser;
        readonly MotionModelInfo _info;
        readonly DiffusionSchedule _schedule;
        readonly float[] _state, _nextState, _context, _noise, _normalised;
        // The initial DDIM noise carried from tick to tick, and this tick's fresh draw.
        readonly float[] _coherentNoise, _freshNoise;
        bool _hasNoise;
        float _noiseRefresh;
        ulong _seed;
        Pcg32 _rng;
        int _steps;

        /// <summary>Ticks of the three model stages of the last <see cref="Step"/> (Stopwatch ticks), for profiling.</summary>
        public long LastEncoderTicks, LastDenoiserTicks;

        public int SampleSize => _denoiser.SampleSize;
        public int ConditionSize => _encoder.InputSize;
        public MotionModelInfo Info => _info;

        /// <summary>DDIM steps K per tick (clamped to 1..T); ignored by regression models.</summary>
        public int SamplingSteps
        {
            get => _steps;
            set => _steps = DdimTimesteps.ClampSteps(value, _schedule.Steps);
        }

        /// <summary>
        /// Share of the initial noise's variance drawn afresh each tick, in [0, 1] (model.md, "Temporally coherent
        /// noise"): 0 (default) keeps one noise draw for the whole session, so consecutive frames are samples of
        /// one smooth trajectory instead of independent draws that flicker; 1 draws independent noise per frame.
        /// </summary>
        public float NoiseRefresh
        {
            get => _noiseRefresh;
            set => _noiseRefresh = float.IsFinite(value) ? Math.Clamp(value, 0f, 1f) : 0f;
        }

        /// <summary>The recurrent state after the last step (zeros after a reset).</summary>
        public ReadOnlySpan<float> State => _state;
        /// <summary>The normalised x0 of the last step, as the denoiser produced it.</summary>
        public ReadOnlySpan<float> LastNormalisedSample => _normalised;

        /// <summary>
        /// Refuses (ArgumentException, at construction only) networks whose sizes do not fit together or do not
        /// match the contract's 69 condition and 125 sample floats, and normalisation tables of the wrong length.
        /// </summary>
        public MotionSampler(IRecurrentEncoder encoder, IDenoiser denoiser, MotionModelInfo info, int samplingSteps, ulong noiseSeed)
        {
            if (encoder == null) throw new ArgumentNullException(nameof(encoder));
            if (denoiser == null) throw new ArgumentNullException(nameof(denoiser));
            Validate(encoder.InputSize, encoder.StateSize, encoder.ContextSize, denoiser.ConditionSize, denoiser.SampleSize, info);
            _encoder = encoder;
            _denoiser = denoiser;
            _info = info;
            _schedule = DiffusionSchedule.Cosine(info.TrainingSteps > 0 ? info.TrainingSteps : DiffusionSchedule.DefaultSteps);
            _state = new float[encoder.StateSize];
            _nextState = new float[encoder.StateSize];
            _context = new float[encoder.ContextSize];
            _noise = new float[SampleLayoutSize];
            _coherentNoise = new float[SampleLayoutSize];
            _freshNoise = new float[SampleLayoutSize];
            _normalised = new float[SampleLayoutSize];
            _seed = noiseSeed;
            _rng = new Pcg32(noiseSeed);
            SamplingSteps = samplingSteps;
        }

        /// <summary>The 125 floats of model.md's sample layout.</summary>
        public const int SampleLayoutSize = 125;

        /// <summary>Refuses (ArgumentException) sizes that do not fit together or the contract, and normalisation
        /// tables of the wrong length: the checks of the constructor, also made by <see cref="BodyTrackerBatch"/>.</summary>
        internal static void Validate(int inputSize, int stateSize, int contextSize, int denoiserContextSize, int sampleSize, MotionModelInfo info)
        {
            if (info == null) throw new ArgumentNullException(nameof(info));
            if (inputSize != ConditionLayout.Size)
                throw new ArgumentException($"encoder takes {inputSize} condition floats, the signals give {ConditionLayout.Size}");
            if (sampleSize != SampleLayoutSize)
                throw new ArgumentException($"denoiser produces {sampleSize} sample floats, the decoder reads {SampleLayoutSize}");
            if (denoiserContextSize != contextSize)
                throw new ArgumentException($"denoiser expects a context of {denoiserContextSize} floats, the encoder gives {contextSize}");
            if (stateSize <= 0)
                throw new ArgumentException("encoder state size must be positive");
            if (info.SampleMean == null || info.SampleStd == null || info.SampleMean.Length != SampleLayoutSize || info.SampleStd.Length != SampleLayoutSize)
                throw new ArgumentException($"sample mean and std need {SampleLayoutSize} values each");
        }

        internal ref readonly DiffusionSchedule Schedule => ref _schedule;

        /// <summary>Recurrent state back to zeros (a teleport). The noise stream continues.</summary>
        public void ResetState()
        {
            Array.Clear(_state, 0, _state.Length);
        }

        /// <summary>Recurrent state to zeros and the noise stream back to its seed (a new session).</summary>
        public void Restart()
        {
            ResetState();
            _rng = new Pcg32(_seed);
            _hasNoise = false;
        }

        /// <summary>Like <see cref="Restart()"/> with a new noise seed (an evaluation gives each clip its own).</summary>
        public void Restart(ulong noiseSeed)
        {
            _seed = noiseSeed;
            Restart();
        }

        public ulong NoiseSeed => _seed;

        /// <summary>
        /// One tick: advances the recurrent state with <paramref name="condition"/> (69 floats) and writes the
        /// de-normalised sample (125 floats) to <paramref name="sample"/>. A non-finite network output is replaced
        /// by the normalisation mean (the average pose), and a non-finite state is reset, so the pipeline never
        /// carries NaN forward.
        /// </summary>
        public void Step(ReadOnlySpan<float> condition, Span<float> sample)
        {
            long t0 = System.Diagnostics.Stopwatch.GetTimestamp();
            _encoder.Step(condition, _state, _nextState, _context);
            AcceptEncoderOutput(_nextState, _context);
            long t1 = System.Diagnostics.Stopwatch.GetTimestamp();

            DrawInitialNoise(_noise);
            if (_info.Mode == MotionModelMode.Regression)
                DdimSampler.Regress(_denoiser, _context, _noise, _normalised);
            else
                DdimSampler.Sample(_denoiser, _schedule, _steps, _context, _noise, _normalised);
            long t2 = System.Diagnostics.Stopwatch.GetTimestamp();
            LastEncoderTicks = t1 - t0;
            LastDenoiserTicks = t2 - t1;
            Finish(_normalised, sample);
        }

        // The three phases of Step, which BodyTrackerBatch runs around one batched call per stage for many samplers.

        /// <summary>Takes the encoder's output as the new state; a non-finite state or context resets the state to
        /// zeros and clears <paramref name="context"/> (in place: the denoiser reads it next).</summary>
        internal void AcceptEncoderOutput(ReadOnlySpan<float> nextState, Span<float> context)
        {
            if (AllFinite(nextState) && AllFinite(context)) nextState.CopyTo(_state);
            else { Array.Clear(_state, 0, _state.Length); context.Clear(); }
        }

        /// <summary>Draws this tick's noise (for every tick, also for regression models, so that switching modes or
        /// K does not shift the stream relative to the trainer's frame index) and writes the initial DDIM noise to
        /// <paramref name="x"/>, which sampling then overwrites with x_t.</summary>
        internal void DrawInitialNoise(Span<float> x)
        {
            DdimSampler.FillNoise(ref _rng, _freshNoise);
            MixCoherentNoise();
            _coherentNoise.AsSpan().CopyTo(x);
        }

        /// <summary>Keeps the normalised x0 (<see cref="LastNormalisedSample"/>) and writes the de-normalised sample; a
        /// non-finite output becomes the normalisation mean (the average pose).</summary>
        internal void Finish(ReadOnlySpan<float> normalised, Span<float> sample)
        {
            normalised.Slice(0, SampleLayoutSize).CopyTo(_normalised);
            float[] mean = _info.SampleMean, std = _info.SampleStd;
            for (int i = 0; i < SampleLayoutSize; i++)
            {
                float v = _normalised[i];
                sample[i] = float.IsFinite(v) ? v * std[i] + mean[i] : mean[i];
            }
        }

        /// <summary>n_t = sqrt(1 - r) n_{t-1} + sqrt(r) e_t in float arithmetic (the trainer does the same in
        /// float32), with n_0 = e_0 after a restart; r = 0 keeps n_0 bit for bit.</summary>
        void MixCoherentNoise()
        {
            if (!_hasNoise)
            {
                _freshNoise.AsSpan().CopyTo(_coherentNoise);
                _hasNoise = true;
                return;
            }
            float keep = (float)Math.Sqrt(1.0 - _noiseRefresh), fresh = (float)Math.Sqrt(_noiseRefresh);
            for (int i = 0; i < SampleLayoutSize; i++)
                _coherentNoise[i] = keep * _coherentNoise[i] + fresh * _freshNoise[i];
        }

        static bool AllFinite(ReadOnlySpan<float> a)
        {
            for (int i = 0; i < a.Length; i++) if (!float.IsFinite(a[i])) return false;
            return true;
        }
    }
}
