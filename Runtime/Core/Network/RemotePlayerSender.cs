using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The sending side of a remote player: numbers its frames and decides when the body message goes out (with
    /// each of the first <see cref="BodyRepeats"/> frames after <see cref="SetBody"/>, so that one lost copy does
    /// not leave the receiver on the default body for an interval, then every <see cref="bodyInterval"/> seconds for
    /// late joiners). Blittable, allocation-free; the caller's netcode sends the bytes (frames unreliable, unordered).
    /// </summary>
    [Serializable]
    public struct RemotePlayerSender
    {
        /// <summary>How often the body is repeated by default (s).</summary>
        public const double DefaultBodyInterval = 1.0;
        /// <summary>Copies of a new body sent with consecutive frames.</summary>
        public const int BodyRepeats = 3;

        /// <summary>Seconds between repeats of the body message.</summary>
        public double bodyInterval;

        BodyShape _body;
        double _lastBodyTime;
        ushort _sequence;
        byte _revision;
        int _bodyPending;
        bool _hasBody;

        public static RemotePlayerSender Create(double bodyInterval = DefaultBodyInterval) =>
            new RemotePlayerSender { bodyInterval = bodyInterval };

        /// <summary>The sequence number the next frame gets.</summary>
        public readonly ushort NextSequence => _sequence;
        public readonly bool HasBody => _hasBody;
        public readonly byte BodyRevision => _revision;

        /// <summary>A new body (a height calibration): a new revision, due at once. An invalid shape is ignored
        /// (false): receivers keep the body they have.</summary>
        public bool SetBody(in BodyShape shape)
        {
            if (!shape.IsValid) return false;
            if (_hasBody) _revision++;
            _body = shape;
            _hasBody = true;
            _bodyPending = BodyRepeats;
            return true;
        }

        /// <summary>Whether a body message should go out with the frame at <paramref name="time"/>.</summary>
        public readonly bool BodyDue(double time) =>
            _hasBody && (_bodyPending > 0 || !(time - _lastBodyTime < (bodyInterval > 0 ? bodyInterval : DefaultBodyInterval)));

        /// <summary>Writes the body message (see <see cref="PlayerMessage.WriteBody"/>) and restarts its interval;
        /// 0 bytes without a body or with too short a span.</summary>
        public int WriteBody(double time, Span<byte> destination)
        {
            if (!_hasBody) return 0;
            int n = PlayerMessage.WriteBody(_body, _revision, destination);
            if (n > 0)
            {
                if (_bodyPending > 0) _bodyPending--;
                _lastBodyTime = time;
            }
            return n;
        }

        /// <summary>Writes this frame's readings (Device order) at <paramref name="time"/> on the sender's clock and
        /// advances the sequence; 0 bytes (and no sequence used) with too short a span.</summary>
        public int WriteFrame(double time, ReadOnlySpan<DeviceReading> readings, Span<byte> destination)
        {
            PlayerFrame frame = PlayerFrame.From(readings, _sequence, time);
            int n = PlayerMessage.WriteFrame(frame, destination);
            if (n > 0) _sequence++;
            return n;
        }
    }
}
