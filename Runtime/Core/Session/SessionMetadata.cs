using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>The META chunk of a session (session-format.md): who recorded what, with which devices and body.</summary>
    public sealed class SessionMetadata
    {
        /// <summary>Unix seconds, UTC; 0 = unknown.</summary>
        public double creationTimeUnix;
        /// <summary>Metres; 0 = unknown.</summary>
        public float userHeight;
        /// <summary>Nominal rate of the ground-truth body frames (Hz).</summary>
        public float bodyFrameRate = 60f;
        /// <summary>In device-id order (signals.md: head, left, right); 1..8 entries.</summary>
        public List<SessionDeviceInfo> devices = new List<SessionDeviceInfo>();
        /// <summary>Rest offsets o_0..o_21 of body-model.md (22 entries), or null when the body is not known.</summary>
        public Vec3[] restOffsets;
        /// <summary>Hash of the model used while recording (e.g. SHA-256 hex); empty if none.</summary>
        public string modelHash = "";
        /// <summary>Free-form key/value pairs, order kept (so a rewrite gives the same bytes).</summary>
        public List<KeyValuePair<string, string>> tags = new List<KeyValuePair<string, string>>();

        /// <summary>HMD and two controllers with the given nominal rate: the usual recording setup.</summary>
        public static SessionMetadata ForHeadAndControllers(float nominalRate)
        {
            var m = new SessionMetadata();
            m.devices.Add(new SessionDeviceInfo("head", nominalRate));
            m.devices.Add(new SessionDeviceInfo("left", nominalRate));
            m.devices.Add(new SessionDeviceInfo("right", nominalRate));
            return m;
        }

        /// <summary>The value of the first tag named <paramref name="key"/>, or null.</summary>
        public string GetTag(string key)
        {
            for (int i = 0; i < tags.Count; i++)
                if (tags[i].Key == key) return tags[i].Value;
            return null;
        }
    }
}
