using System;
using System.Globalization;
using System.IO;
using EgoMDM.Core;
using EgoMDM.Onnx;

namespace EgoMDM.Samples.RemotePlayers
{
    /// <summary>
    /// Two players on one machine replay recorded sessions to each other: each player's device frames are encoded,
    /// sent through its own lossy channel, and the other side rebuilds the body from them (receiver, gatherer,
    /// tracker), as two headsets in a multiplayer game would. Prints what each side sees once a second and the
    /// stream's counters at the end.
    /// usage: dotnet run --project DotNet~/EgoMDM.RemotePlayersDemo -- [SESSION_A SESSION_B] [--loss PERCENT] [--jitter MS]
    /// </summary>
    public static class Program
    {
        sealed class Side
        {
            public string Name;
            public SessionFrames Frames;
            public RemotePlayerSender Sender;
            public LossyChannel Channel;
            public RemotePlayerReceiver Receiver;
            public DeviceGatherer Gatherer;
            public BodyTracker Tracker;
            public int Next;
            public long BodyChanges;
            public long Bytes;
        }

        const double LoopRate = 90.0;

        public static int Main(string[] args)
        {
            double loss = 5, jitter = 50;
            var paths = new System.Collections.Generic.List<string>();
            for (int i = 0; i < args.Length; i++)
            {
                if (args[i] == "--loss" && i + 1 < args.Length) loss = double.Parse(args[++i], CultureInfo.InvariantCulture);
                else if (args[i] == "--jitter" && i + 1 < args.Length) jitter = double.Parse(args[++i], CultureInfo.InvariantCulture);
                else paths.Add(args[i]);
            }
            string root = PackageRoot();
            if (paths.Count == 0)
            {
                string sessions = Path.Combine(root, "Samples~", "HeadlessDemo", "Sessions");
                string[] found = Directory.GetFiles(sessions, "*.egosession");
                Array.Sort(found, StringComparer.Ordinal);
                paths.AddRange(new[] { found[0], found[found.Length - 1] });
            }
            if (paths.Count != 2) { Console.Error.WriteLine("give two sessions, or none for two bundled ones"); return 1; }

            using OnnxMotionModel model = OnnxMotionModel.Load(Path.Combine(root, "Runtime", "Models"));
            var channel = new LossyChannelSettings { loss = loss / 100, latency = 0.03, jitter = jitter / 1000 };
            Side a = Create(paths[0], model, channel, 1), b = Create(paths[1], model, channel, 2);
            Console.WriteLine($"A: {a.Name}\nB: {b.Name}\nchannel: {loss}% loss, 30 ms latency, 0..{jitter} ms jitter\n");

            double duration = Math.Max(a.Frames.Duration, b.Frames.Duration);
            var buffer = new byte[PlayerMessage.MaxSize];
            var readings = new DeviceReading[3];
            var samples = new DevicePose[3];
            var fresh = new bool[3];
            double nextPrint = 1.0;
            // Both players start their sessions at local time 0; the session's own times are shifted onto it.
            for (long step = 0; step / LoopRate <= duration + 0.5; step++)
            {
                double now = step / LoopRate;
                foreach (Side s in new[] { a, b })
                {
                    // The sending player: every frame due by now.
                    while (s.Next < s.Frames.Count && s.Frames.Time(s.Next) - s.Frames.StartTime <= now)
                    {
                        double t = s.Frames.Time(s.Next) - s.Frames.StartTime;
                        if (s.Sender.BodyDue(t)) Send(s, buffer, s.Sender.WriteBody(t, buffer), now);
                        Send(s, buffer, s.Sender.WriteFrame(t, s.Frames.Readings(s.Next), buffer), now);
                        s.Next++;
                    }
                    // The other player: what the channel delivered, played back into its copy of the body.
                    int n;
                    while ((n = s.Channel.Receive(now, buffer)) > 0) s.Receiver.Receive(new ReadOnlySpan<byte>(buffer, 0, n), now);
                    if (s.Receiver.Counters.bodyChanges != s.BodyChanges)
                    {
                        s.BodyChanges = s.Receiver.Counters.bodyChanges;
                        s.Tracker.SetShape(s.Receiver.Body);
                    }
                    s.Receiver.Read(now, readings);
                    s.Gatherer.Gather(readings, samples, fresh);
                    for (int d = 0; d < 3; d++) if (fresh[d]) s.Tracker.AddSample((Device)d, samples[d]);
                    s.Tracker.Update(now);
                }
                if (now >= nextPrint)
                {
                    nextPrint += 1.0;
                    Console.WriteLine($"t = {now,4:0.0} s   B sees A: {Describe(a)}   A sees B: {Describe(b)}");
                }
            }
            Console.WriteLine();
            foreach (Side s in new[] { a, b })
            {
                RemotePlayerCounters c = s.Receiver.Counters;
                Console.WriteLine($"{s.Name}: sent {s.Channel.Sent} messages ({s.Bytes / Math.Max(1e-9, s.Frames.Duration) / 1000:0.00} KB/s), " +
                    $"lost {s.Channel.Lost}, reordered {s.Channel.Reordered}; received {c.acceptedFrames} frames, {c.late} late, " +
                    $"{c.duplicates} duplicates; reads extrapolated {c.extrapolatedReads}, in gaps {c.gapReads}; body height {s.Receiver.Body.Height:0.00} m");
            }
            return 0;
        }

        static Side Create(string path, OnnxMotionModel model, in LossyChannelSettings channel, ulong seed)
        {
            Session session = SessionReader.ReadFile(path).Session;
            var settings = BodyTrackerSettings.Default;
            settings.samplingSteps = model.Info.DefaultSamplingSteps;
            var side = new Side
            {
                Name = Path.GetFileNameWithoutExtension(path),
                Frames = new SessionFrames(session),
                Sender = RemotePlayerSender.Create(),
                Channel = new LossyChannel(channel, seed),
                Receiver = new RemotePlayerReceiver(),
                Gatherer = DeviceGatherer.Create(),
                Tracker = new BodyTracker(model, model, model.Info, settings),
            };
            if (session.metadata.restOffsets != null && session.metadata.restOffsets.Length == Skeleton.JointCount)
                side.Sender.SetBody(BodyShape.FromOffsets(session.metadata.restOffsets));
            return side;
        }

        static void Send(Side s, byte[] buffer, int n, double now)
        {
            if (n == 0) return;
            s.Channel.Send(new ReadOnlySpan<byte>(buffer, 0, n), now);
            s.Bytes += n;
        }

        static string Describe(Side s)
        {
            if (!s.Tracker.HasPose) return "(nothing yet)".PadRight(44);
            Vec3 pelvis = s.Tracker.CurrentPose.rootPosition;
            return FormattableString.Invariant($"pelvis ({pelvis.x,5:0.00}, {pelvis.y,4:0.00}, {pelvis.z,5:0.00}), {s.Receiver.PlaybackDelay * 1000,3:0} ms buffered");
        }

        /// <summary>The package's root: the first folder up from here with the package's package.json.</summary>
        static string PackageRoot()
        {
            foreach (string start in new[] { Directory.GetCurrentDirectory(), AppContext.BaseDirectory })
                for (string dir = start; dir != null; dir = Path.GetDirectoryName(dir))
                    if (File.Exists(Path.Combine(dir, "package.json")) && File.ReadAllText(Path.Combine(dir, "package.json")).Contains("\"com.egomdm.body\""))
                        return dir;
            throw new DirectoryNotFoundException("run from inside the com.egomdm.body package");
        }
    }
}
