using System.Collections.Generic;
using EgoMDM.Core;
using EgoMDM.Onnx;

namespace EgoMDM.Cli
{
    /// <summary>Options shared by the verbs that run the model: --model, --steps, --seed, --noise-refresh,
    /// --foot-plant, --leg-softness, --filter.</summary>
    public sealed class TrackerOptions
    {
        public static readonly string[] Valued = { "model", "steps", "seed", "noise-refresh", "foot-plant", "leg-softness", "filter" };
        public const string Help =
            "  --model DIR     model folder with egomdm.json (default: the bundled Runtime/Models)\n" +
            "  --steps K       DDIM steps per frame, 1..1000 (default: the model's, 5)\n" +
            "  --seed N        seed of the diffusion noise (and of --masking seed where a command has it); session i of a list uses N + i,\n" +
            "                  as the trainer's evaluate does per clip (default 12345)\n" +
            "  --noise-refresh R  share of the diffusion noise redrawn each frame, 0..1: 0 keeps one draw per\n" +
            "                  session (temporally coherent, default), 1 draws independent noise per frame\n" +
            "  --foot-plant W  how strongly contact feet stay planted, 0..1 (IkSettings.footPlantWeight;\n" +
            "                  default 0.5, 0 = off)\n" +
            "  --leg-softness S  the legs' soft reach, 0..0.5 of the leg's length (LimbSettings.softness;\n" +
            "                  default 0.01, 0 = the hard cap)\n" +
            "  --filter F      output filter (IkSettings.outputFilter, a One Euro filter on the decoded sample):\n" +
            "                  off (default) or MINCUTOFF,BETA[,DCUTOFF] (Hz, Hz per unit/s, Hz; DCUTOFF default 1)\n";

        /// <summary>The trainer's evaluate default, so both sides draw the same masks and noise by default.</summary>
        public const ulong DefaultSeed = 12345;

        public string Model;
        public int Steps;
        public ulong Seed;
        public float NoiseRefresh;
        public float FootPlant;
        public float LegSoftness;
        public OutputFilterSettings Filter;

        public static TrackerOptions From(string verb, CommandLine cl) => new TrackerOptions
        {
            Model = cl.String("model"),
            Steps = cl.Int(verb, "steps", 0, 1, 1000),
            Seed = cl.ULong(verb, "seed", DefaultSeed),
            NoiseRefresh = cl.Float(verb, "noise-refresh", 0f, 0f, 1f),
            FootPlant = cl.Float(verb, "foot-plant", IkSettings.DefaultFootPlantWeight, 0f, 1f),
            LegSoftness = cl.Float(verb, "leg-softness", LimbSettings.DefaultLegSoftness, 0f, LimbSettings.MaxSoftness),
            Filter = ParseFilter(verb, cl.String("filter", "off")),
        };

        /// <summary><c>off</c>, or <c>MINCUTOFF,BETA[,DCUTOFF]</c> with cutoffs in (0, 1000] Hz and beta in [0, 1000].</summary>
        public static OutputFilterSettings ParseFilter(string verb, string text)
        {
            if (string.Equals(text.Trim(), "off", System.StringComparison.OrdinalIgnoreCase))
                return new OutputFilterSettings(false, OutputFilterSettings.DefaultMinCutoff, OutputFilterSettings.DefaultBeta,
                    OutputFilterSettings.DefaultDerivativeCutoff);
            string[] parts = text.Split(',');
            var v = new float[3] { 0f, 0f, OutputFilterSettings.DefaultDerivativeCutoff };
            bool ok = parts.Length == 2 || parts.Length == 3;
            for (int i = 0; ok && i < parts.Length; i++)
                ok = float.TryParse(parts[i], System.Globalization.NumberStyles.Float,
                    System.Globalization.CultureInfo.InvariantCulture, out v[i]) && float.IsFinite(v[i]);
            ok = ok && v[0] > 0f && v[0] <= OutputFilterSettings.MaxCutoff && v[1] >= 0f && v[1] <= OutputFilterSettings.MaxBeta &&
                 v[2] > 0f && v[2] <= OutputFilterSettings.MaxCutoff;
            if (!ok)
                throw CliError.Usage($"{verb}: --filter must be 'off' or MINCUTOFF,BETA[,DCUTOFF] (cutoffs in (0, 1000] Hz, beta in [0, 1000]), got '{text}'.");
            return new OutputFilterSettings(true, v[0], v[1], v[2]);
        }

        /// <summary>The filter as the JSON and the tables name it: <c>off</c> or <c>MINCUTOFF,BETA,DCUTOFF</c>.</summary>
        public string FilterLabel => Filter.enabled
            ? string.Format(System.Globalization.CultureInfo.InvariantCulture, "{0:G},{1:G},{2:G}", Filter.minCutoff, Filter.beta, Filter.derivativeCutoff)
            : "off";

        public BodyTracker CreateTracker(OnnxMotionModel model) => new BodyTracker(model, model, model.Info, CreateSettings(model));

        /// <summary>The tracker settings these options describe (also for a <see cref="BodyTrackerBatch"/>'s avatars).</summary>
        public BodyTrackerSettings CreateSettings(OnnxMotionModel model)
        {
            var settings = BodyTrackerSettings.Default;
            settings.samplingSteps = Steps > 0 ? Steps : model.Info.DefaultSamplingSteps;
            settings.noiseSeed = Seed;
            settings.noiseRefresh = NoiseRefresh;
            settings.ik.footPlantWeight = FootPlant;
            settings.ik.leftLeg.softness = LegSoftness;
            settings.ik.rightLeg.softness = LegSoftness;
            settings.ik.outputFilter = Filter;
            return settings;
        }

        public int EffectiveSteps(OnnxMotionModel model) =>
            model.Info.Mode == MotionModelMode.Regression ? 1 : (Steps > 0 ? Steps : model.Info.DefaultSamplingSteps);

        public static List<string> With(params string[] more)
        {
            var all = new List<string>(Valued);
            all.AddRange(more);
            return all;
        }
    }
}
