using EgoMDM.Core;
using Unity.Burst;
using Unity.Collections;
using Unity.Jobs;

namespace EgoMDM
{
    /// <summary>
    /// Decode + limb IK of every pending tick of every avatar in the scene, one request per index: the core's
    /// <see cref="DecodeRequest.Decode"/>, which gives the tracker's immediate-mode pose bit for bit.
    /// Strict float mode: the decoder's NaN and infinity guards must survive compilation (Fast would delete them).
    /// </summary>
    [BurstCompile(FloatPrecision.Standard, FloatMode.Strict)]
    public struct DecodePosesJob : IJobParallelFor
    {
        [ReadOnly] public NativeArray<DecodeRequest> requests;
        public NativeArray<BodyPose> poses;

        public void Execute(int index)
        {
            DecodeRequest.Decode(requests.AsReadOnlySpan()[index], ref poses.AsSpan()[index]);
        }
    }
}
