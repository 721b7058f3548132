using System;
using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>
    /// A recording of a live body: each frame's device readings turned into samples by the body's own code
    /// (<see cref="DeviceFeed"/>: gathering, then grip to wrist once for the controller profile, so the session holds
    /// what the tracker was fed and replays without a profile), and the body's poses as ground truth. Writes through
    /// <see cref="SessionRecorder"/> (chunks flushed as they fill, each flush interval forced to disk, never over an
    /// existing file). The recorder component and the editor tests drive it.
    /// </summary>
    public sealed class LiveRecording : IDisposable
    {
        public const string ControllerProfileTag = "controller_profile";

        DeviceFeed _feed;
        readonly DevicePose[] _samples = new DevicePose[DevicePose.DeviceCount];
        readonly bool[] _fresh = new bool[DevicePose.DeviceCount];

        public LiveRecording(SessionRecorder recorder, ControllerProfile profile)
        {
            Recorder = recorder ?? throw new ArgumentNullException(nameof(recorder));
            _feed = DeviceFeed.Create(GripToWrist.For(profile));
        }

        /// <summary>
        /// Starts a recording in a new file of the folder (<see cref="SessionRecorder.CreateFile"/>): refuses with
        /// <see cref="SessionRecordingException"/> a folder that cannot be written or a bad name, touching nothing.
        /// </summary>
        public static LiveRecording Start(string folder, string name, in BodyShape shape, float userHeight, ControllerProfile profile,
            double creationTimeUnix, SessionRecorderSettings settings, IEnumerable<KeyValuePair<string, string>> tags = null)
        {
            var all = new List<KeyValuePair<string, string>> { new KeyValuePair<string, string>(ControllerProfileTag, profile.ToString()) };
            if (tags != null) all.AddRange(tags);
            SessionMetadata metadata = RecordingMetadata.For(shape, userHeight, creationTimeUnix, 0f, all);
            return new LiveRecording(SessionRecorder.CreateFile(folder, name, metadata, settings), profile);
        }

        public SessionRecorder Recorder { get; }
        public bool IsRecording => Recorder.IsRecording;

        /// <summary>One frame's readings (head, left, right); returns how many samples were recorded.</summary>
        public int AddReadings(ReadOnlySpan<DeviceReading> readings)
        {
            if (!Recorder.IsRecording) return 0;
            _feed.Feed(readings, _samples, _fresh, null);
            int n = 0;
            for (int d = 0; d < DevicePose.DeviceCount; d++)
                if (_fresh[d] && Recorder.RecordSample((Device)d, _samples[d])) n++;
            return n;
        }

        /// <summary>The body's pose shown at <paramref name="time"/> (the devices' clock).</summary>
        public bool AddPose(double time, in BodyPose pose) => Recorder.RecordBodyPose(time, pose);

        /// <summary>Writes what is pending and closes the file (idempotent).</summary>
        public void Stop() => Recorder.Finish();

        public void Dispose() => Stop();
    }
}
