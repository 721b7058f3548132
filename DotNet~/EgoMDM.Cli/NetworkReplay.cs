using System;
using EgoMDM.Core;

namespace EgoMDM.Cli
{
    /// <summary>What one session gave through the network: per-frame remote joints and the stream's figures.</summary>
    public sealed class NetworkReplayResult
    {
        public string Name;
        public int Frames;
        /// <summary>The remote body's global joint positions, Frames * 22, on the sender's timeline.</summary>
        public Vec3[] Joints;
        /// <summary>The first frame the stream gave a body for: before it no head frame had arrived (the first frames
        /// were lost or late), so there is nothing to compare. Metrics start there.</summary>
        public int FirstFrame;
        /// <summary>Frames after <see cref="FirstFrame"/> without a tick of their own (run inside a catch-up): they
        /// repeat the pose before them.</summary>
        public int UnplayedFrames;
        public long Messages, Bytes;
        public double Seconds;
        /// <summary>Mean time the remote body runs behind the sender (s): the channel's delay plus the jitter buffer's.</summary>
        public double MeanLag;
        public long Reads;
        public RemotePlayerCounters Receiver;
        public long ChannelLost, ChannelReordered, ChannelDuplicated, ChannelCorrupted;
        public TrackerCounters Tracker;
    }

    /// <summary>
    /// Replays a recorded session as a remote player's stream: its device samples, grouped into frames
    /// (<see cref="SessionFrames"/>), go through a
    /// <see cref="RemotePlayerSender"/>, a seeded <see cref="LossyChannel"/> and a <see cref="RemotePlayerReceiver"/>
    /// into a <see cref="DeviceGatherer"/> and a <see cref="BodyTracker"/>, as on the receiving player's machine.
    /// The receiving game loop runs at <see cref="LoopRate"/>; both machines share one clock (the receiver does not
    /// know it and maps the clocks itself). The tracker is fed on the sender's timeline (each read restamped with the
    /// receiver's playback time) and ticks on the ground truth's frame times, so the remote body at frame f is
    /// compared with the truth at f; its delay is reported apart (<see cref="NetworkReplayResult.MeanLag"/>).
    /// The remote tracker starts with the default body and takes the sender's once its body message arrives.
    /// </summary>
    public static class NetworkReplay
    {
        public const double LoopRate = 120.0;

        public static NetworkReplayResult Run(string name, Session session, BodyTracker tracker, in LossyChannelSettings channelSettings,
            ulong channelSeed, in RemotePlayerReceiverSettings receiverSettings, ulong noiseSeed)
        {
            SessionReconstructor.CheckTimeSpan(name, session);
            if (!session.HasGroundTruth) throw CliError.Input($"{name}: no ground truth (BODY frames) to compare with.");
            double[] times = session.frameTimes;
            int frames = times.Length;
            var result = new NetworkReplayResult { Name = name, Frames = frames, Joints = new Vec3[frames * Skeleton.JointCount] };
            if (frames == 0) return result;

            var stream = new SessionFrames(session);
            tracker.Reset(noiseSeed);
            tracker.SetShape(BodyShape.Default);
            tracker.SetTickOrigin(times[0]);

            var sender = RemotePlayerSender.Create();
            sender.SetBody(SessionReconstructor.ShapeOf(session));
            var channel = new LossyChannel(channelSettings, channelSeed, capacity: 1024);
            var receiver = new RemotePlayerReceiver(receiverSettings);
            var gatherer = DeviceGatherer.Create();
            var buffer = new byte[PlayerMessage.MaxSize];
            var readings = new DeviceReading[3];
            var samples = new DevicePose[3];
            var fresh = new bool[3];
            var recorded = new bool[frames];
            Span<Vec3> pose = stackalloc Vec3[Skeleton.JointCount];
            long bodyChanges = 0;
            bool started = false;
            double lagSum = 0;

            double end = times[frames - 1];
            double start = stream.Count > 0 ? Math.Min(times[0], stream.StartTime) : times[0];
            int next = 0;
            // Long enough for the slowest channel and the largest playback delay to deliver the last frame.
            double stop = end + channelSettings.latency + channelSettings.jitter + receiverSettings.maxDelay + receiverSettings.playbackDelay + 0.5;
            for (long step = 0; ; step++)
            {
                double local = start + step / LoopRate;
                if (local > stop) break;
                while (next < stream.Count && stream.Time(next) <= local)
                {
                    double t = stream.Time(next);
                    if (sender.BodyDue(t)) Send(channel, buffer, sender.WriteBody(t, buffer), t, result);
                    Send(channel, buffer, sender.WriteFrame(t, stream.Readings(next), buffer), t, result);
                    next++;
                }
                int n;
                while ((n = channel.Receive(local, buffer)) > 0) receiver.Receive(new ReadOnlySpan<byte>(buffer, 0, n), local);
                if (receiver.Counters.bodyChanges != bodyChanges)
                {
                    bodyChanges = receiver.Counters.bodyChanges;
                    tracker.SetShape(receiver.Body);
                }
                receiver.Read(local, readings);
                double playback = receiver.PlaybackTime;
                if (double.IsNaN(playback)) continue;
                // Past the last frame the sender has stopped: its silence is the end, not a gap to report.
                if (playback > end + 1.0 / 60.0) break;
                result.Reads++;
                lagSum += local - playback;
                for (int d = 0; d < 3; d++) readings[d].timestamp = playback;
                gatherer.Gather(readings, samples, fresh);
                for (int d = 0; d < 3; d++)
                    if (fresh[d]) tracker.AddSample((Device)d, samples[d]);
                long held = tracker.Counters.heldTicks;
                if (tracker.Update(playback + 1e-7) == 0 || !tracker.HasPose) continue;
                // Ticks before the first head frame hold the rest pose: the remote body has not started yet.
                if (!started && tracker.Counters.heldTicks > held) continue;
                int f = (int)Math.Floor((tracker.CurrentTime - times[0]) * 60.0 + 0.5);
                if (f < 0 || f >= frames) continue;
                if (!started) { started = true; result.FirstFrame = f; }
                tracker.CurrentPose.CopyPositions(pose);
                pose.CopyTo(result.Joints.AsSpan(f * Skeleton.JointCount, Skeleton.JointCount));
                recorded[f] = true;
            }
            // A frame whose tick ran inside a catch-up (or never) repeats the pose before it.
            if (!started) result.FirstFrame = frames;
            for (int f = result.FirstFrame; f < frames; f++)
            {
                if (recorded[f]) continue;
                result.UnplayedFrames++;
                if (f > result.FirstFrame) result.Joints.AsSpan((f - 1) * Skeleton.JointCount, Skeleton.JointCount).CopyTo(result.Joints.AsSpan(f * Skeleton.JointCount, Skeleton.JointCount));
            }
            result.Seconds = stream.Duration;
            result.MeanLag = result.Reads > 0 ? lagSum / result.Reads : double.NaN;
            result.Receiver = receiver.Counters;
            result.ChannelLost = channel.Lost;
            result.ChannelReordered = channel.Reordered;
            result.ChannelDuplicated = channel.Duplicated;
            result.ChannelCorrupted = channel.Corrupted;
            result.Tracker = tracker.Counters;
            return result;
        }

        static void Send(LossyChannel channel, byte[] buffer, int n, double t, NetworkReplayResult result)
        {
            if (n == 0) return;
            channel.Send(new ReadOnlySpan<byte>(buffer, 0, n), t);
            result.Messages++;
            result.Bytes += n;
        }


    }
}
