using System;

namespace EgoMDM.Core
{
    /// <summary>How a <see cref="LossyChannel"/> mistreats messages.</summary>
    [Serializable]
    public struct LossyChannelSettings
    {
        /// <summary>Share of messages lost, 0..1, independently.</summary>
        public double loss;
        /// <summary>Fixed one-way delay (s).</summary>
        public double latency;
        /// <summary>Extra delay per message, uniform in [0, jitter] (s): beyond a frame's interval it reorders.</summary>
        public double jitter;
        /// <summary>Share of messages delivered twice (the copy with its own jitter), 0..1.</summary>
        public double duplicate;
        /// <summary>Share of messages with one bit flipped, 0..1.</summary>
        public double corruption;
    }

    /// <summary>
    /// An in-memory unreliable, unordered channel for simulations, tests and samples: messages are lost, delayed,
    /// jittered (hence reordered), duplicated or corrupted by a seeded generator, so every run with one seed is the
    /// same. Storage is fixed at construction; a message sent while every slot is in flight is lost (counted in
    /// <see cref="Overflowed"/>). Allocation-free after the constructor.
    /// </summary>
    public sealed class LossyChannel
    {
        readonly byte[] _data;
        readonly int[] _length;
        readonly double[] _due;
        readonly long[] _order;
        readonly int _maxSize;
        LossyChannelSettings _settings;
        Pcg32 _rng;
        long _sent, _newestDelivered = -1;

        public LossyChannel(in LossyChannelSettings settings, ulong seed, int capacity = 256, int maxMessageSize = PlayerMessage.MaxSize)
        {
            if (capacity < 1) throw new ArgumentOutOfRangeException(nameof(capacity));
            if (maxMessageSize < 1) throw new ArgumentOutOfRangeException(nameof(maxMessageSize));
            _settings = settings;
            _rng = new Pcg32(seed);
            _maxSize = maxMessageSize;
            _data = new byte[capacity * maxMessageSize];
            _length = new int[capacity];
            _due = new double[capacity];
            _order = new long[capacity];
        }

        public ref readonly LossyChannelSettings Settings => ref _settings;
        public long Sent => _sent;
        public long Lost { get; private set; }
        public long Duplicated { get; private set; }
        public long Corrupted { get; private set; }
        public long Delivered { get; private set; }
        /// <summary>Deliveries of a message sent before one already delivered.</summary>
        public long Reordered { get; private set; }
        public long Overflowed { get; private set; }
        /// <summary>Messages in flight.</summary>
        public int InFlight { get; private set; }

        /// <summary>Sends a message at <paramref name="time"/> (s); a message longer than the channel's largest is
        /// refused (false), as a transport's MTU would.</summary>
        public bool Send(ReadOnlySpan<byte> message, double time)
        {
            if (message.Length > _maxSize || message.Length == 0) return false;
            long order = _sent++;
            if (_rng.NextDouble() < _settings.loss)
            {
                Lost++;
                return true;
            }
            Enqueue(message, time, order);
            if (_rng.NextDouble() < _settings.duplicate)
            {
                Duplicated++;
                Enqueue(message, time, order);
            }
            return true;
        }

        /// <summary>The earliest message due at or before <paramref name="time"/>, copied into
        /// <paramref name="destination"/>; returns its length, or 0 when none is due (or the span is too short).</summary>
        public int Receive(double time, Span<byte> destination)
        {
            int best = -1;
            for (int i = 0; i < _length.Length; i++)
                if (_length[i] > 0 && _due[i] <= time && (best < 0 || _due[i] < _due[best])) best = i;
            if (best < 0 || destination.Length < _length[best]) return 0;
            int n = _length[best];
            _data.AsSpan(best * _maxSize, n).CopyTo(destination);
            _length[best] = 0;
            InFlight--;
            Delivered++;
            if (_order[best] < _newestDelivered) Reordered++;
            else _newestDelivered = _order[best];
            return n;
        }

        void Enqueue(ReadOnlySpan<byte> message, double time, long order)
        {
            int slot = -1;
            for (int i = 0; i < _length.Length; i++)
                if (_length[i] == 0) { slot = i; break; }
            if (slot < 0)
            {
                Overflowed++;
                return;
            }
            Span<byte> d = _data.AsSpan(slot * _maxSize, message.Length);
            message.CopyTo(d);
            if (_rng.NextDouble() < _settings.corruption)
            {
                Corrupted++;
                uint bit = _rng.NextUInt() % (uint)(message.Length * 8);
                d[(int)(bit / 8)] ^= (byte)(1 << (int)(bit % 8));
            }
            _length[slot] = message.Length;
            _due[slot] = time + Math.Max(0.0, _settings.latency) + Math.Max(0.0, _settings.jitter) * _rng.NextDouble();
            _order[slot] = order;
            InFlight++;
        }
    }
}
