using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;
using EgoMDM.Core;

namespace EgoMDM.Cli
{
    /// <summary>Session paths from the command line (files, or folders searched for *.egosession) and their reading.</summary>
    public static class SessionFiles
    {
        public const string Extension = ".egosession";

        public static List<string> Expand(IEnumerable<string> paths)
        {
            var files = new List<string>();
            foreach (string p in paths)
            {
                if (File.Exists(p)) { files.Add(p); continue; }
                if (Directory.Exists(p))
                {
                    var found = new List<string>(Directory.GetFiles(p, "*" + Extension, SearchOption.AllDirectories));
                    found.Sort(StringComparer.Ordinal);
                    if (found.Count == 0) throw CliError.Input($"{p}: no {Extension} files in this folder.");
                    files.AddRange(found);
                    continue;
                }
                throw CliError.Input($"{p}: no such file or folder.");
            }
            return files;
        }

        /// <summary>
        /// Reads a session; when it is damaged, says on stderr which chunks were lost and what they held
        /// (<see cref="DamageReport"/>): every command that reads sessions warns the same way.
        /// </summary>
        public static SessionReadResult Read(string path)
        {
            SessionReadResult read = ReadQuietly(path);
            if (!read.IsClean) Console.Error.Write(DamageReport(path, read));
            return read;
        }

        static SessionReadResult ReadQuietly(string path)
        {
            try
            {
                return SessionReader.ReadFile(path);
            }
            catch (SessionFormatException e)
            {
                throw CliError.Input($"{path}: not a readable session ({e.Message}); record one with the Unity recorder or make one with: cd Training~ && python3 -m egomdm_train.make_sessions --bvh FILE.bvh --out DIR");
            }
            catch (IOException e)
            {
                throw CliError.Input($"{path}: cannot read ({e.Message}).");
            }
            catch (UnauthorizedAccessException e)
            {
                throw CliError.Input($"{path}: cannot read ({e.Message}).");
            }
        }

        public static string NameOf(string path) => Path.GetFileNameWithoutExtension(path);

        /// <summary>
        /// The damage warning: one line per finding with the chunk (sequence number, type, byte offset), the kind
        /// of damage, the bytes skipped, the samples and frames lost and the time range when known.
        /// <code>
        /// warning: S.egosession: damaged, 2 findings; every intact chunk was used:
        ///   chunk #4 DEVS at byte 860: CRC mismatch, 1298 bytes skipped; 4 samples lost, between 0.047 s and 0.125 s
        /// </code>
        /// </summary>
        public static string DamageReport(string path, SessionReadResult read)
        {
            var sb = new StringBuilder();
            int n = read.Damage.Count;
            sb.Append("warning: ").Append(path).Append(": damaged, ").Append(n).Append(n == 1 ? " finding" : " findings")
                .Append("; every intact chunk was used:\n");
            foreach (SessionDamage d in read.Damage) sb.Append("  ").Append(Describe(d)).Append('\n');
            long samples = 0, frames = 0;
            bool countsKnown = false;
            foreach (SessionDamage d in read.Damage)
                if (d.Kind == SessionDamageKind.CountMismatch) { samples = d.LostSamples; frames = d.LostFrames; countsKnown = true; }
            if (countsKnown)
                sb.Append("  in all (END totals against the chunks found): ").Append(Lost(samples, frames) ?? "nothing").Append(" lost\n");
            return sb.ToString();
        }

        /// <summary>One finding in words (see <see cref="DamageReport"/>).</summary>
        public static string Describe(SessionDamage d)
        {
            var sb = new StringBuilder();
            if (d.Sequence >= 0) sb.Append("chunk #").Append(d.Sequence.ToString(CultureInfo.InvariantCulture)).Append(' ');
            if (d.ChunkType != 0) sb.Append(SessionFormat.TypeName(d.ChunkType).TrimEnd()).Append(' ');
            sb.Append("at byte ").Append(d.Offset.ToString(CultureInfo.InvariantCulture)).Append(": ").Append(KindInWords(d.Kind));
            bool skipped = d.Kind == SessionDamageKind.TruncatedChunk || d.Kind == SessionDamageKind.BadSync
                || d.Kind == SessionDamageKind.BadLength || d.Kind == SessionDamageKind.CrcMismatch;
            if (skipped) sb.Append(", ").Append(d.Length.ToString(CultureInfo.InvariantCulture)).Append(" bytes skipped");
            else if (d.Kind != SessionDamageKind.MissingEnd && d.Kind != SessionDamageKind.MissingMetadata) sb.Append(" (").Append(d.Message).Append(')');
            string lost = Lost(d.LostSamples, d.LostFrames);
            bool losesData = skipped || d.Kind == SessionDamageKind.SequenceGap || d.Kind == SessionDamageKind.MalformedPayload
                || d.Kind == SessionDamageKind.InvalidValues;
            if (lost != null && d.Kind != SessionDamageKind.CountMismatch) sb.Append("; ").Append(lost).Append(" lost");
            else if (losesData && (d.LostSamples < 0 || d.LostFrames < 0)) sb.Append("; what it held is unknown");
            string when = TimeRange(d.LostFrom, d.LostTo);
            if (when != null) sb.Append(lost != null || losesData ? ", " : "; ").Append(when);
            return sb.ToString();
        }

        static string Lost(long samples, long frames)
        {
            string s = samples > 0 ? samples.ToString(CultureInfo.InvariantCulture) + (samples == 1 ? " sample" : " samples") : null;
            string f = frames > 0 ? frames.ToString(CultureInfo.InvariantCulture) + (frames == 1 ? " body frame" : " body frames") : null;
            return s != null && f != null ? s + " and " + f : s ?? f;
        }

        static string TimeRange(double from, double to)
        {
            string F(double t) => t.ToString("0.000", CultureInfo.InvariantCulture) + " s";
            bool hasFrom = !double.IsNaN(from), hasTo = !double.IsNaN(to);
            if (hasFrom && hasTo) return "between " + F(from) + " and " + F(to);
            if (hasFrom) return "after " + F(from);
            if (hasTo) return "before " + F(to);
            return null;
        }

        static string KindInWords(SessionDamageKind kind)
        {
            switch (kind)
            {
                case SessionDamageKind.HeaderCorrupt: return "file header damaged, version 1.0 assumed";
                case SessionDamageKind.TruncatedChunk: return "cut off (the file ends inside it)";
                case SessionDamageKind.BadSync: return "no chunk marker where a chunk should start";
                case SessionDamageKind.BadLength: return "impossible payload length";
                case SessionDamageKind.CrcMismatch: return "CRC mismatch";
                case SessionDamageKind.SequenceGap: return "chunks missing before it";
                case SessionDamageKind.MalformedPayload: return "inconsistent content, dropped";
                case SessionDamageKind.InvalidValues: return "invalid values";
                case SessionDamageKind.MissingMetadata: return "no intact metadata, defaults used";
                case SessionDamageKind.UnexpectedChunk: return "unexpected chunk, ignored";
                case SessionDamageKind.MissingEnd: return "no END chunk: the recording was not closed";
                case SessionDamageKind.CountMismatch: return "END totals differ from the chunks found";
                case SessionDamageKind.TrailingData: return "bytes after the END chunk, ignored";
                default: return kind.ToString();
            }
        }
    }
}
