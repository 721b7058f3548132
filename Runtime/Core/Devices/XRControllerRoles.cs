using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Picks the left and right controller among the connected ones, every frame, by the hand usage the runtime gives
    /// them: controllers connect, disconnect and swap hands (OpenXR rebinds a controller's role when the user swaps
    /// them), so a role is never cached. Among several controllers claiming one hand (a second pair left on the desk),
    /// a tracked one wins over an untracked one, then the most recently updated, then the first listed, so the choice
    /// is stable while nothing changes. A controller without a hand usage is never used: guessing its hand would put
    /// the wrong hand on the body.
    /// </summary>
    public static class XRControllerRoles
    {
        /// <summary>Index into <paramref name="candidates"/> of the controller for <paramref name="hand"/>, or -1.</summary>
        public static int Choose(ReadOnlySpan<XRControllerCandidate> candidates, XRHandUsage hand)
        {
            int best = -1;
            for (int i = 0; i < candidates.Length; i++)
            {
                if (candidates[i].usage != hand || hand == XRHandUsage.None) continue;
                if (best < 0 || Better(candidates[i], candidates[best])) best = i;
            }
            return best;
        }

        static bool Better(in XRControllerCandidate a, in XRControllerCandidate b)
        {
            if (a.isTracked != b.isTracked) return a.isTracked;
            return a.lastUpdateTime > b.lastUpdateTime;
        }
    }
}
