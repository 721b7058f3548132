using System;
using System.IO;
using EgoMDM.Core;

namespace EgoMDM.Cli
{
    /// <summary>What a reconstruction leaves on disk: the BVH of the prediction and the PNG filmstrip.</summary>
    public static class Outputs
    {
        public static void WriteBvh(string path, Reconstruction rec)
        {
            try
            {
                Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(path)));
                BvhWriter.WriteFile(path, rec.Shape, rec.Roots, rec.LocalRotations);
            }
            catch (IOException e)
            {
                throw CliError.Input($"{path}: cannot write ({e.Message}).");
            }
            catch (UnauthorizedAccessException e)
            {
                throw CliError.Input($"{path}: cannot write ({e.Message}).");
            }
        }

        public static void WriteFilmstrip(string path, Reconstruction rec, Session session, string title)
        {
            int n = rec.Frames;
            var pred = new Vec3[n][];
            var truth = rec.HasGroundTruth ? new Vec3[n][] : null;
            var devices = new Vec3[n][];
            var tracked = new bool[n][];
            for (int f = 0; f < n; f++)
            {
                pred[f] = new Vec3[Skeleton.JointCount];
                System.Array.Copy(rec.Joints, f * Skeleton.JointCount, pred[f], 0, Skeleton.JointCount);
                if (truth != null) truth[f] = session.JointPositionsOf(f).ToArray();
                devices[f] = new[] { rec.Devices[3 * f], rec.Devices[3 * f + 1], rec.Devices[3 * f + 2] };
                tracked[f] = new[] { rec.DeviceTracked[3 * f], rec.DeviceTracked[3 * f + 1], rec.DeviceTracked[3 * f + 2] };
            }
            // Seen from in front of the user's first heading, whatever way they face in the world.
            Quat heading = CanonicalFrame.FromHmd(Vec3.Zero, rec.FirstHeadRotation).rotation * Quat.YawRotation(System.MathF.PI);
            try
            {
                Filmstrip.Write(path, title, pred, truth, devices, tracked, heading);
            }
            catch (IOException e)
            {
                throw CliError.Input($"{path}: cannot write ({e.Message}).");
            }
            catch (UnauthorizedAccessException e)
            {
                throw CliError.Input($"{path}: cannot write ({e.Message}).");
            }
        }
    }
}
