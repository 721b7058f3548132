using System.Collections.Generic;
using EgoMDM.Core;
using EgoMDM.Onnx;

namespace EgoMDM.Cli
{
    /// <summary>Options shared by the verbs that run the model: --model, --steps, --seed, --noise-refresh,
    /// --foot-plant, --leg-softness.</summary>
    public sealed class TrackerOptions
    {
        public static readonly string[] Valued = { "model", "steps", "seed", "noise-refresh", "foot-plant", "leg-softness" };
        public const string Help =
            "  --model DIR     model folder with egomdm.json (default: the bundled Runtime/Models)\n" +
            "  --steps K       DDIM steps per frame, 1..1000 (default: the model's, 5)\n" +
            "  --seed N        seed of the diffusion noise and of --masking seed; session i of a list uses N + i,\n" +
            "                  as the trainer's evaluate does per clip (default 12345)\n" +
            "  --noise-refresh R  share of the diffusion noise redrawn each frame, 0..1: 0 keeps one draw per\n" +
            "                  session (temporally coherent, default), 1 draws independent noise per frame\n" +
            "  --foot-plant W  how strongly contact feet stay planted, 0..1 (IkSettings.footPlantWeight;\n" +
            "                  default 0.5, 0 = off)\n" +
            "  --leg-softness S  the legs' soft reach, 0..0.5 of the leg's length (LimbSettings.softness;\n" +
            "                  default 0.01, 0 = the hard cap)\n";

        /// <summary>The trainer's evaluate default, so both sides draw the same masks and noise by default.</summary>
        public const ulong DefaultSeed = 12345;

        public string Model;
        public int Steps;
        public ulong Seed;
        public float NoiseRefresh;
        public float FootPlant;
        public float LegSoftness;

        public static TrackerOptions From(string verb, CommandLine cl) => new TrackerOptions
        {
            Model = cl.String("model"),
            Steps = cl.Int(verb, "steps", 0, 1, 1000),
            Seed = cl.ULong(verb, "seed", DefaultSeed),
            NoiseRefresh = cl.Float(verb, "noise-refresh", 0f, 0f, 1f),
            FootPlant = cl.Float(verb, "foot-plant", IkSettings.DefaultFootPlantWeight, 0f, 1f),
            LegSoftness = cl.Float(verb, "leg-softness", LimbSettings.DefaultLegSoftness, 0f, LimbSettings.MaxSoftness),
        };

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
