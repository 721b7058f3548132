using System;
using System.IO;

namespace EgoMDM.Core
{
    /// <summary>
    /// Reads a session for the replay window without exceptions: a file that cannot be read, is not a session or
    /// is of a newer major version gives false and one message (nothing is changed on disk); a damaged session is
    /// read as far as it goes (true, its damage in <see cref="SessionReadResult.Damage"/> and
    /// <see cref="DamageWarning"/>); a session that cannot be replayed (no head samples, a corrupt span) gives
    /// false and <see cref="SessionReplay.ValidationError"/>'s message, with what was read still returned.
    /// </summary>
    public static class SessionLoad
    {
        public static bool TryRead(string path, out SessionReadResult result, out string error)
        {
            result = null;
            error = null;
            if (string.IsNullOrEmpty(path)) { error = "no session file given"; return false; }
            try
            {
                result = SessionReader.ReadFile(path);
            }
            catch (SessionFormatException e) { error = $"{path}: not a readable session ({e.Message})"; return false; }
            catch (FileNotFoundException) { error = $"{path}: no such file"; return false; }
            catch (DirectoryNotFoundException) { error = $"{path}: no such folder"; return false; }
            catch (IOException e) { error = $"{path}: cannot read ({e.Message})"; return false; }
            catch (UnauthorizedAccessException e) { error = $"{path}: cannot read ({e.Message})"; return false; }
            string invalid = SessionReplay.ValidationError(result.Session);
            if (invalid != null) { error = $"{path}: {invalid}"; return false; }
            return true;
        }

        /// <summary>One line per finding of a damaged read (null when the read was clean).</summary>
        public static string DamageWarning(SessionReadResult result)
        {
            if (result == null || result.IsClean) return null;
            var lines = new System.Text.StringBuilder();
            lines.Append($"the session is damaged ({result.Damage.Count} finding(s)); every intact chunk was used:");
            foreach (SessionDamage d in result.Damage) lines.Append("\n  ").Append(d.ToString());
            return lines.ToString();
        }
    }
}
