using System;
using System.Collections.Generic;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM.Editor
{
    /// <summary>
    /// What the session importer makes of an .egosession file: its summary (<see cref="SessionSummary"/>) in
    /// serialisable form. The recording itself stays in the file (<see cref="assetPath"/>); the replay window reads
    /// it from there.
    /// </summary>
    [HelpURL("https://github.com/egomdm/com.egomdm.body/blob/main/Documentation~/session-importer.md")]
    public sealed class EgoSessionAsset : ScriptableObject
    {
        [Serializable]
        public sealed class DeviceRow
        {
            public string name;
            public float nominalRate;
            public int sampleCount;
            public double measuredRate;
            /// <summary>Untracked spans (session seconds), as pairs start, end.</summary>
            public double[] untracked = Array.Empty<double>();
        }

        [SerializeField] string m_Error;
        [SerializeField] long m_FileBytes;
        [SerializeField] int m_MinorVersion;
        [SerializeField] double m_StartTime, m_EndTime;
        [SerializeField] List<DeviceRow> m_Devices = new List<DeviceRow>();
        [SerializeField] bool m_HasGroundTruth;
        [SerializeField] int m_GroundTruthFrames;
        [SerializeField] float m_GroundTruthRate;
        [SerializeField] float m_UserHeight;
        [SerializeField] string m_Licence, m_Source, m_Clip, m_Dataset;
        [SerializeField] List<string> m_Tags = new List<string>();
        [SerializeField] List<string> m_Damage = new List<string>();
        [SerializeField] string m_ReplayProblem;

        /// <summary>Why the file could not be read at all (not a session, a newer version, unreadable), or null.</summary>
        public string error => string.IsNullOrEmpty(m_Error) ? null : m_Error;
        public bool isReadable => error == null;
        public long fileBytes => m_FileBytes;
        public int minorVersion => m_MinorVersion;
        public double startTime => m_StartTime;
        public double endTime => m_EndTime;
        public double duration => m_EndTime - m_StartTime;
        public IReadOnlyList<DeviceRow> devices => m_Devices;
        public bool hasGroundTruth => m_HasGroundTruth;
        public int groundTruthFrames => m_GroundTruthFrames;
        public float groundTruthRate => m_GroundTruthRate;
        public float userHeight => m_UserHeight;
        public string licence => m_Licence;
        public string source => m_Source;
        public string clip => m_Clip;
        public string dataset => m_Dataset;
        /// <summary>Every tag as "key = value", in the recording's order.</summary>
        public IReadOnlyList<string> tags => m_Tags;
        /// <summary>One line per finding of the reader; empty for a clean file.</summary>
        public IReadOnlyList<string> damage => m_Damage;
        public string replayProblem => string.IsNullOrEmpty(m_ReplayProblem) ? null : m_ReplayProblem;
        public bool canReplay => isReadable && replayProblem == null;

        internal void SetError(string message, long bytes)
        {
            m_Error = message;
            m_FileBytes = bytes;
        }

        internal void Fill(SessionSummary s)
        {
            m_Error = null;
            m_FileBytes = s.FileBytes;
            m_MinorVersion = s.MinorVersion;
            m_StartTime = s.StartTime;
            m_EndTime = s.EndTime;
            m_Devices.Clear();
            foreach (DeviceSummary d in s.Devices)
            {
                var row = new DeviceRow { name = d.Name, nominalRate = d.NominalRate, sampleCount = d.SampleCount, measuredRate = d.MeasuredRate };
                row.untracked = new double[2 * d.Untracked.Count];
                for (int i = 0; i < d.Untracked.Count; i++)
                {
                    row.untracked[2 * i] = d.Untracked[i].Start;
                    row.untracked[2 * i + 1] = d.Untracked[i].End;
                }
                m_Devices.Add(row);
            }
            m_HasGroundTruth = s.HasGroundTruth;
            m_GroundTruthFrames = s.GroundTruthFrames;
            m_GroundTruthRate = s.GroundTruthRate;
            m_UserHeight = s.UserHeight;
            m_Licence = s.Licence;
            m_Source = s.Source;
            m_Clip = s.Clip;
            m_Dataset = s.Dataset;
            m_Tags.Clear();
            foreach (KeyValuePair<string, string> t in s.Tags) m_Tags.Add(t.Key + " = " + t.Value);
            m_Damage.Clear();
            m_Damage.AddRange(s.Damage);
            m_ReplayProblem = s.ReplayProblem;
        }
    }
}
