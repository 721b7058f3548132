using System;
using System.Globalization;

namespace EgoMDM.Core
{
    /// <summary>How the recorder window writes elapsed time and size (invariant culture, so logs read alike).</summary>
    public static class RecordingReadout
    {
        /// <summary>"m:ss.f" under an hour, "h:mm:ss" from one hour; negative or non-finite times as 0.</summary>
        public static string Elapsed(double seconds)
        {
            if (!double.IsFinite(seconds) || seconds < 0) seconds = 0;
            long tenths = (long)Math.Floor(seconds * 10);
            long whole = tenths / 10;
            if (whole >= 3600)
                return string.Format(CultureInfo.InvariantCulture, "{0}:{1:00}:{2:00}", whole / 3600, whole / 60 % 60, whole % 60);
            return string.Format(CultureInfo.InvariantCulture, "{0}:{1:00}.{2}", whole / 60, whole % 60, tenths % 10);
        }

        /// <summary>Bytes as "n B", "n.n KB", "n.n MB" or "n.nn GB" (1024-based).</summary>
        public static string Size(long bytes)
        {
            if (bytes < 0) bytes = 0;
            if (bytes < 1024) return bytes.ToString(CultureInfo.InvariantCulture) + " B";
            if (bytes < 1024L * 1024) return (bytes / 1024.0).ToString("0.0", CultureInfo.InvariantCulture) + " KB";
            if (bytes < 1024L * 1024 * 1024) return (bytes / (1024.0 * 1024)).ToString("0.0", CultureInfo.InvariantCulture) + " MB";
            return (bytes / (1024.0 * 1024 * 1024)).ToString("0.00", CultureInfo.InvariantCulture) + " GB";
        }
    }
}
