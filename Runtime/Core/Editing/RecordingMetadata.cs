using System;
using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>The META chunk of a session recorded in the editor: the three devices, the body the avatar was
    /// decoded with (so a replay decodes with the same body), and where it came from.</summary>
    public static class RecordingMetadata
    {
        public const string SourceValue = "unity-recorder";

        /// <param name="creationTimeUnix">Unix seconds (UTC) the recording began</param>
        /// <param name="deviceRate">nominal device rate (Hz; 0 = unknown: the runtime decides)</param>
        /// <param name="extraTags">more tags (the scene, the Unity version), kept in order after "source"</param>
        public static SessionMetadata For(in BodyShape shape, float userHeight, double creationTimeUnix, float deviceRate = 0f,
            IEnumerable<KeyValuePair<string, string>> extraTags = null)
        {
            SessionMetadata m = SessionMetadata.ForHeadAndControllers(float.IsFinite(deviceRate) && deviceRate > 0f ? deviceRate : 0f);
            m.creationTimeUnix = double.IsFinite(creationTimeUnix) && creationTimeUnix > 0 ? creationTimeUnix : 0;
            m.userHeight = float.IsFinite(userHeight) && userHeight > 0f ? userHeight : shape.Height;
            m.bodyFrameRate = 60f;
            m.restOffsets = new Vec3[SessionFormat.JointCount];
            for (int j = 0; j < SessionFormat.JointCount; j++) m.restOffsets[j] = shape.Offset(j);
            m.tags.Add(new KeyValuePair<string, string>(SessionSummary.SourceTag, SourceValue));
            if (extraTags != null)
                foreach (KeyValuePair<string, string> t in extraTags)
                    if (!string.IsNullOrEmpty(t.Key)) m.tags.Add(new KeyValuePair<string, string>(t.Key, t.Value ?? ""));
            return m;
        }
    }
}
