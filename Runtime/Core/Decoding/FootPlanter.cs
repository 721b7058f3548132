using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The foot plant (model.md, decoding step 0): a per-session filter on the sample between the denoiser and the
    /// decoder. Each tick, each ankle's relative position moves, horizontally, toward where this planter put that
    /// ankle in the world on the previous tick, by <c>weight</c> times the ankle's contact probability. A foot the
    /// network calls planted therefore stays put instead of trembling, and a foot in the air is left alone.
    /// <para>Why on the sample and not after the IK: the targets then go through the same limb IK as always, so the
    /// knee follows and every bone keeps its length. Why horizontal only: the network's foot height is what keeps
    /// the feet on the floor (Ground), and it does not drift the way the horizontal position trembles.</para>
    /// <para>Fallbacks: an ankle more than <see cref="ReleaseDistance"/> (horizontally) from where it was planted is
    /// released (a step the contact missed, or a jump of the frame); an ankle or pelvis that is not finite leaves that
    /// ankle untouched and forgotten; a non-finite contact probability pulls nothing; a corrupt frame is sanitised as
    /// the decoder does (<see cref="CanonicalFrame.GetSanitized"/>).
    /// Training~/egomdm_train/sample.py (<c>plant_feet</c>) mirrors it; Tests/Golden/footplant.txt checks that they
    /// agree. A small value type (two positions, two flags; no references): copy it to fork a session,
    /// <see cref="Reset"/> it for a new one.</para>
    /// </summary>
    internal struct FootPlanter
    {
        /// <summary>Horizontal distance (m) beyond which a planted ankle lets go.</summary>
        public const float ReleaseDistance = 0.20f;

        Vec3 _left, _right;
        bool _hasLeft, _hasRight;

        /// <summary>Whether an ankle (0 left, 1 right) has a position from the previous tick to be pulled toward.</summary>
        public readonly bool HasPlant(int side) => side == 0 ? _hasLeft : _hasRight;

        /// <summary>Where an ankle stood in the world after the previous tick's plant (valid when
        /// <see cref="HasPlant"/>).</summary>
        public readonly Vec3 Planted(int side) => side == 0 ? _left : _right;

        /// <summary>Forgets both ankles: the next tick pulls nothing (a new session, a teleport, a gap).</summary>
        public void Reset()
        {
            _hasLeft = _hasRight = false;
        }

        /// <summary>
        /// Plants the ankles of one tick's de-normalised sample <paramref name="x"/> in place (only the two ankles'
        /// relative positions change) and remembers where they stand. <paramref name="weight"/> is
        /// <see cref="IkSettings.SanitizedFootPlantWeight"/>; 0 or below, or a non-finite weight, pulls nothing but
        /// still remembers. A sample shorter than <see cref="SampleLayout.Size"/> is left alone and both ankles are
        /// forgotten.
        /// </summary>
        public void Apply(Span<float> x, in CanonicalFrame frame, float weight)
        {
            if (x.Length < SampleLayout.Size)
            {
                Reset();
                return;
            }
            frame.GetSanitized(out Vec3 origin, out Quat yRot);
            float w = float.IsFinite(weight) ? Math.Clamp(weight, 0f, 1f) : 0f;
            Vec3 pelvis = new Vec3(x[SampleLayout.PelvisPosition], x[SampleLayout.PelvisPosition + 1],
                x[SampleLayout.PelvisPosition + 2]);
            PlantOne(x, SampleLayout.RelativePosition(LeftAnkleIndex), x[SampleLayout.Contacts + 0], pelvis, origin, yRot,
                w, ref _left, ref _hasLeft);
            PlantOne(x, SampleLayout.RelativePosition(RightAnkleIndex), x[SampleLayout.Contacts + 1], pelvis, origin, yRot,
                w, ref _right, ref _hasRight);
        }

        // Indices into SampleLayout.RelativeJoints (L_elbow, R_elbow, L_wrist, R_wrist, L_knee, R_knee, L_ankle, R_ankle);
        // contacts 0 and 1 are the same ankles.
        const int LeftAnkleIndex = 6;
        const int RightAnkleIndex = 7;

        static void PlantOne(Span<float> x, int start, float contact, Vec3 pelvis, Vec3 origin, Quat yRot, float weight,
            ref Vec3 planted, ref bool has)
        {
            Vec3 rel = new Vec3(x[start], x[start + 1], x[start + 2]);
            if (!rel.IsFinite || !pelvis.IsFinite)
            {
                has = false;
                return;
            }
            if (has && weight > 0f)
            {
                // Where the planted ankle is, relative to this tick's pelvis in this tick's canonical axes.
                Vec3 want = Quat.Inverse(yRot) * (planted - origin) - pelvis;
                float dx = want.x - rel.x, dz = want.z - rel.z;
                if (dx * dx + dz * dz <= ReleaseDistance * ReleaseDistance)
                {
                    float c = float.IsFinite(contact) ? Math.Clamp(contact, 0f, 1f) : 0f;
                    float pull = weight * c;
                    rel = new Vec3(rel.x + pull * dx, rel.y, rel.z + pull * dz);
                    x[start] = rel.x;
                    x[start + 2] = rel.z;
                }
            }
            planted = origin + yRot * (pelvis + rel);
            has = true;
        }
    }
}
