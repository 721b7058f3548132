using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Everything the decode + IK half of a tick needs, in one blittable struct: the planted 125-float sample, the
    /// tick's canonical frame, the three device poses, the user's body and the IK settings. A
    /// <see cref="BodyTracker"/> in deferred mode (<see cref="BodyTracker.DeferDecode"/>) produces these instead of
    /// decoding, so that a Burst job can decode every avatar of a scene in one pass; <see cref="Decode"/> gives the
    /// pose the tracker's immediate mode would have given, bit for bit (both call <see cref="PoseDecoder"/>).
    /// </summary>
    [Serializable]
    public unsafe struct DecodeRequest
    {
        public const int SampleSize = SampleLayout.Size;

        fixed float _sample[SampleSize];
        public CanonicalFrame frame;
        public DevicePose head;
        public DevicePose left;
        public DevicePose right;
        public BodyShape shape;
        public IkSettings ik;

        public readonly float Sample(int index) => _sample[index];

        /// <summary>Copies up to 125 floats in; missing entries are 0 (the decoder's own fallback).</summary>
        public void SetSample(ReadOnlySpan<float> sample)
        {
            int n = Math.Min(sample.Length, SampleSize);
            for (int i = 0; i < n; i++) _sample[i] = sample[i];
            for (int i = n; i < SampleSize; i++) _sample[i] = 0f;
        }

        /// <summary>
        /// Decode + limb IK of one request into <paramref name="pose"/>. Static, allocation-free, no exceptions, no
        /// managed types: callable from a Burst job. Non-finite values fall back as <see cref="PoseDecoder"/> documents.
        /// </summary>
        public static void Decode(in DecodeRequest request, ref BodyPose pose)
        {
            fixed (DecodeRequest* r = &request)
            {
                var x0 = new ReadOnlySpan<float>(r->_sample, SampleSize);
                PoseDecoder.Decode(x0, r->frame, r->head, r->left, r->right, r->shape, r->ik, ref pose);
            }
        }
    }
}
