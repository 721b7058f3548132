using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Turns each frame's raw <see cref="DeviceReading"/>s (head, left, right) into the <see cref="DevicePose"/>
    /// samples the tracker is fed, one set of rules for every device source (signals.md, "Gathering device
    /// readings"). Blittable, allocation-free and exception-free: the per-frame <see cref="Gather"/> can run in a
    /// Burst job.
    /// <para>Rules, per device:</para>
    /// <list type="number">
    /// <item>Position is valid only with <see cref="DeviceTrackingFlags.Position"/> and <c>isTracked</c>, and only
    /// when finite and not exactly (0, 0, 0) (what XR input APIs return for a pose they do not have). An invalid
    /// position gives an untracked sample whose position is held at the last valid one (the origin before any).</item>
    /// <item>Rotation is valid only with <see cref="DeviceTrackingFlags.Rotation"/>, finite and of non-zero length
    /// (it is normalised); otherwise the last valid rotation is held (identity before any).</item>
    /// <item>A reading whose timestamp is not finite or does not advance past the device's previous sample is not
    /// fed again: a source that repeats a value within a frame, or runs its clock backwards, adds nothing.</item>
    /// <item>A device that disconnects yields one untracked sample at the held pose, stamped with the first
    /// disconnected reading's time that advances past its previous sample, and then nothing while disconnected.</item>
    /// <item>A reconnect starts clean: no held position or rotation from before the disconnect. The timestamp rule
    /// carries across it, so the tracker always sees increasing times; <see cref="Reset"/> clears that too.</item>
    /// <item>The head's user presence (headset taken off) is the source's business: it reports the head untracked
    /// and the tracker holds the pose.</item>
    /// </list>
    /// </summary>
    [Serializable]
    public unsafe struct DeviceGatherer
    {
        const byte HasPosition = 1, HasRotation = 2, FedFlag = 4, Connected = 8, DisconnectPending = 16;

        fixed float _position[DevicePose.DeviceCount * 3];
        fixed float _rotation[DevicePose.DeviceCount * 4];
        fixed double _lastTime[DevicePose.DeviceCount];
        fixed byte _state[DevicePose.DeviceCount];

        /// <summary>A gatherer that has seen nothing (the same as <c>default</c>).</summary>
        public static DeviceGatherer Create() => default;

        /// <summary>Forgets everything: held poses, connection states and the timestamps already fed.</summary>
        public void Reset() => this = default;

        /// <summary>Whether the device has fed at least one sample since the last <see cref="Reset"/>.</summary>
        public readonly bool HasFed(Device device) => (_state[(int)device] & FedFlag) != 0;

        /// <summary>Time of the device's last fed sample (NaN before any).</summary>
        public readonly double LastTimestamp(Device device) =>
            (_state[(int)device] & FedFlag) != 0 ? _lastTime[(int)device] : double.NaN;

        /// <summary>
        /// Applies the rules to this frame's readings (Device order). For each device with a new sample writes
        /// <c>samples[d]</c> and sets <c>fresh[d] = true</c>; <c>fresh[d] = false</c> means nothing new to feed and
        /// leaves <c>samples[d]</c> as it was. Devices beyond the shortest span (or beyond 3) are left out.
        /// Allocation-free, never throws.
        /// </summary>
        public void Gather(ReadOnlySpan<DeviceReading> readings, Span<DevicePose> samples, Span<bool> fresh)
        {
            int n = Math.Min(Math.Min(readings.Length, samples.Length), Math.Min(fresh.Length, DevicePose.DeviceCount));
            for (int d = 0; d < fresh.Length; d++) fresh[d] = false;
            for (int d = 0; d < n; d++)
                fresh[d] = GatherOne(d, readings[d], ref samples[d]);
        }

        bool GatherOne(int d, in DeviceReading r, ref DevicePose sample)
        {
            byte state = _state[d];
            double t = r.timestamp;
            bool timeFinite = !double.IsNaN(t) && !double.IsInfinity(t);
            bool advances = timeFinite && ((state & FedFlag) == 0 || t > _lastTime[d]);

            if (!r.connected)
            {
                // Just disconnected: one untracked sample at the held pose is owed.
                if ((state & Connected) != 0) state = (byte)((state & ~Connected) | DisconnectPending);
                bool emit = (state & DisconnectPending) != 0 && advances;
                if (emit)
                {
                    sample = new DevicePose(HeldPosition(d), HeldRotation(d), false, t);
                    _lastTime[d] = t;
                    // Nothing from before the disconnect survives it.
                    state = (byte)((state & ~(DisconnectPending | HasPosition | HasRotation)) | FedFlag);
                }
                _state[d] = state;
                return emit;
            }

            // Connected now (first time or a reconnect): start clean, keep only the timestamp floor.
            if ((state & Connected) == 0) state = (byte)((state & FedFlag) | Connected);
            _state[d] = state;
            if (!advances) return false;

            bool positionValid = (r.trackingState & DeviceTrackingFlags.Position) != 0 && r.isTracked
                && r.position.IsFinite && r.position.LengthSquared > 0f;
            if (positionValid)
            {
                _position[3 * d] = r.position.x; _position[3 * d + 1] = r.position.y; _position[3 * d + 2] = r.position.z;
                state |= HasPosition;
            }
            if ((r.trackingState & DeviceTrackingFlags.Rotation) != 0 && r.rotation.IsFinite)
            {
                Quat q = r.rotation;
                float n2 = q.LengthSquared;
                if (n2 > 1e-12f && !float.IsInfinity(n2))
                {
                    float inv = 1f / MathF.Sqrt(n2);
                    _rotation[4 * d] = q.x * inv; _rotation[4 * d + 1] = q.y * inv;
                    _rotation[4 * d + 2] = q.z * inv; _rotation[4 * d + 3] = q.w * inv;
                    state |= HasRotation;
                }
            }
            _state[d] = (byte)(state | FedFlag);
            _lastTime[d] = t;
            sample = new DevicePose(HeldPosition(d), HeldRotation(d), positionValid, t);
            return true;
        }

        readonly Vec3 HeldPosition(int d) =>
            (_state[d] & HasPosition) != 0 ? new Vec3(_position[3 * d], _position[3 * d + 1], _position[3 * d + 2]) : Vec3.Zero;

        readonly Quat HeldRotation(int d) =>
            (_state[d] & HasRotation) != 0
                ? new Quat(_rotation[4 * d], _rotation[4 * d + 1], _rotation[4 * d + 2], _rotation[4 * d + 3])
                : Quat.Identity;
    }
}
