using System;
using System.Collections.Generic;
using System.Globalization;

namespace EgoMDM.Cli
{
    /// <summary>
    /// A verb's arguments: <c>--name value</c>, <c>--name=value</c>, boolean flags and positionals. Small on purpose:
    /// every verb declares its options, so an unknown or malformed one is a usage error that names it.
    /// </summary>
    public sealed class CommandLine
    {
        readonly Dictionary<string, string> _values = new Dictionary<string, string>(StringComparer.Ordinal);
        readonly HashSet<string> _flags = new HashSet<string>(StringComparer.Ordinal);
        public List<string> Positionals { get; } = new List<string>();
        public bool Help { get; private set; }

        /// <param name="valued">option names that take a value (without dashes)</param>
        /// <param name="flags">option names that take none</param>
        public static CommandLine Parse(string verb, IReadOnlyList<string> args, int start, ICollection<string> valued, ICollection<string> flags)
        {
            var cl = new CommandLine();
            for (int i = start; i < args.Count; i++)
            {
                string a = args[i];
                if (a == "--help" || a == "-h") { cl.Help = true; continue; }
                if (a == "--") { for (i++; i < args.Count; i++) cl.Positionals.Add(args[i]); break; }
                if (!a.StartsWith("--", StringComparison.Ordinal) || a.Length == 2)
                {
                    if (a.StartsWith("-", StringComparison.Ordinal) && a.Length > 1 && !IsNumber(a))
                        throw CliError.Usage($"{verb}: unknown option '{a}'; see 'egomdm {verb} --help'.");
                    cl.Positionals.Add(a);
                    continue;
                }
                string name = a.Substring(2), value = null;
                int eq = name.IndexOf('=');
                if (eq >= 0) { value = name.Substring(eq + 1); name = name.Substring(0, eq); }
                if (flags.Contains(name))
                {
                    if (value != null) throw CliError.Usage($"{verb}: --{name} takes no value.");
                    cl._flags.Add(name);
                }
                else if (valued.Contains(name))
                {
                    if (value == null)
                    {
                        if (i + 1 >= args.Count) throw CliError.Usage($"{verb}: --{name} needs a value; see 'egomdm {verb} --help'.");
                        value = args[++i];
                    }
                    cl._values[name] = value;
                }
                else throw CliError.Usage($"{verb}: unknown option '--{name}'; see 'egomdm {verb} --help'.");
            }
            return cl;
        }

        static bool IsNumber(string s) => double.TryParse(s, NumberStyles.Float, CultureInfo.InvariantCulture, out _);

        public bool Flag(string name) => _flags.Contains(name);

        public string String(string name, string fallback = null) => _values.TryGetValue(name, out string v) ? v : fallback;

        public int Int(string verb, string name, int fallback, int min, int max)
        {
            if (!_values.TryGetValue(name, out string v)) return fallback;
            if (!int.TryParse(v, NumberStyles.Integer, CultureInfo.InvariantCulture, out int n))
                throw CliError.Usage($"{verb}: --{name} must be an integer, got '{v}'.");
            if (n < min || n > max)
                throw CliError.Usage($"{verb}: --{name} must be between {min} and {max}, got {n}.");
            return n;
        }

        public ulong ULong(string verb, string name, ulong fallback)
        {
            if (!_values.TryGetValue(name, out string v)) return fallback;
            if (!ulong.TryParse(v, NumberStyles.Integer, CultureInfo.InvariantCulture, out ulong n))
                throw CliError.Usage($"{verb}: --{name} must be a non-negative integer, got '{v}'.");
            return n;
        }

        public float Float(string verb, string name, float fallback, float min, float max)
        {
            if (!_values.TryGetValue(name, out string v)) return fallback;
            if (!float.TryParse(v, NumberStyles.Float, CultureInfo.InvariantCulture, out float f) || !float.IsFinite(f))
                throw CliError.Usage($"{verb}: --{name} must be a number, got '{v}'.");
            if (f < min || f > max)
                throw CliError.Usage($"{verb}: --{name} must be between {min.ToString(CultureInfo.InvariantCulture)} and {max.ToString(CultureInfo.InvariantCulture)}, got {v}.");
            return f;
        }

        public string Choice(string verb, string name, string fallback, params string[] choices)
        {
            string v = String(name, fallback);
            foreach (string c in choices) if (c == v) return v;
            throw CliError.Usage($"{verb}: --{name} must be one of {string.Join("|", choices)}, got '{v}'.");
        }
    }
}
