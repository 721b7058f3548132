using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The output filter (model.md, decoding step 0b): a <see cref="OneEuroFilter"/> on every channel of the
    /// de-normalised sample but the contacts, after the foot plant and before the decoder, so the IK consumes
    /// smoothed targets and still puts every bone at its length.
    /// <para>Why on the sample: the wrists' IK targets are the tracked controllers' poses (unfiltered) times the
    /// sample's wrist-in-controller offset, so a tracked hand still meets its controller, and the head anchor still
    /// puts the head at the HMD. Why in world axes: the sample's pelvis and relative positions are in the HMD's
    /// canonical frame, which turns with the head; filtered there, a head turn would drag the body. The pelvis
    /// position, the pelvis rotation's two rot6d columns and the eight relative joints (as world positions) are
    /// filtered in the world and put back into this tick's frame; local rotations, the wrist-in-controller offsets
    /// and the twists do not depend on the frame and are filtered as they are. A planted foot that stands still in
    /// the world therefore stays still.</para>
    /// <para>Allocation-free and exception-free; the state is one blittable <see cref="OneEuroState"/> per sample
    /// entry (<see cref="SampleLayout.Size"/>), kept per avatar by the tracker and reset with the foot plant
    /// (new session, teleport, head loss, skipped ticks). Training~/egomdm_train/smoothing.py mirrors it.</para>
    /// </summary>
    internal static class SampleFilter
    {
        /// <summary>The tick period the tracker filters at (the model's 60 Hz).</summary>
        public const float TickSeconds = 1f / 60f;

        /// <summary>Forgets every channel: the next sample passes through unchanged.</summary>
        public static void Reset(Span<OneEuroState> state)
        {
            for (int i = 0; i < state.Length; i++) state[i] = default;
        }

        /// <summary>Filters one tick's sample <paramref name="x"/> in place. <paramref name="settings"/> is
        /// <see cref="IkSettings.SanitizedOutputFilter"/>; when it is off, or <paramref name="x"/> or
        /// <paramref name="state"/> is shorter than <see cref="SampleLayout.Size"/>, the sample is left alone and the
        /// state is reset. A corrupt frame is sanitised as the decoder does.</summary>
        public static void Apply(Span<float> x, in CanonicalFrame frame, Span<OneEuroState> state,
            in OutputFilterSettings settings, float dt)
        {
            if (!settings.enabled || x.Length < SampleLayout.Size || state.Length < SampleLayout.Size)
            {
                Reset(state);
                return;
            }
            frame.GetSanitized(out Vec3 origin, out Quat yRot);
            Quat inv = Quat.Inverse(yRot);

            Span<float> w = stackalloc float[SampleLayout.Size];
            for (int i = 0; i < SampleLayout.Size; i++) w[i] = x[i];
            Vec3 pelvis = Read3(x, SampleLayout.PelvisPosition);
            Write3(w, SampleLayout.PelvisPosition, origin + yRot * pelvis);
            int r6 = SampleLayout.TorsoRotation(0);
            Write3(w, r6, yRot * Read3(x, r6));
            Write3(w, r6 + 3, yRot * Read3(x, r6 + 3));
            for (int k = 0; k < SampleLayout.RelativePositionCount; k++)
            {
                int s = SampleLayout.RelativePosition(k);
                Write3(w, s, origin + yRot * (pelvis + Read3(x, s)));
            }

            int first = SampleLayout.Contacts + SampleLayout.ContactCount;
            for (int i = first; i < SampleLayout.Size; i++)
                w[i] = OneEuroFilter.Step(ref state[i], w[i], dt, settings.minCutoff, settings.beta, settings.derivativeCutoff);

            for (int i = first; i < SampleLayout.Size; i++) x[i] = w[i];
            Vec3 filteredPelvis = Read3(w, SampleLayout.PelvisPosition);
            Write3(x, SampleLayout.PelvisPosition, inv * (filteredPelvis - origin));
            Write3(x, r6, inv * Read3(w, r6));
            Write3(x, r6 + 3, inv * Read3(w, r6 + 3));
            for (int k = 0; k < SampleLayout.RelativePositionCount; k++)
            {
                int s = SampleLayout.RelativePosition(k);
                Write3(x, s, inv * (Read3(w, s) - filteredPelvis));
            }
        }

        static Vec3 Read3(ReadOnlySpan<float> v, int start) => new Vec3(v[start], v[start + 1], v[start + 2]);

        static void Write3(Span<float> v, int start, Vec3 value)
        {
            v[start] = value.x;
            v[start + 1] = value.y;
            v[start + 2] = value.z;
        }
    }
}
