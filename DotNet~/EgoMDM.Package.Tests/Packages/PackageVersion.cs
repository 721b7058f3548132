using System;
using System.Collections.Generic;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// A UPM version (SemVer 2: <c>major.minor.patch[-prerelease][+build]</c>), ordered as SemVer orders them:
    /// numerically per part, a prerelease below its release, prerelease identifiers numeric-before-alphanumeric.
    /// Unity versions (<c>6000.0</c>, <c>2022.3.11f1</c>) parse too: missing parts are 0, the release suffix
    /// (<c>a</c>/<c>b</c>/<c>f</c>/<c>p</c> + number) orders alpha &lt; beta &lt; final &lt; patch.
    /// </summary>
    public readonly struct PackageVersion : IComparable<PackageVersion>
    {
        public readonly int Major, Minor, Patch;
        public readonly string Prerelease; // "" for a release
        public readonly string Text;

        PackageVersion(int major, int minor, int patch, string prerelease, string text)
        {
            Major = major; Minor = minor; Patch = patch; Prerelease = prerelease; Text = text;
        }

        public static PackageVersion Parse(string text)
        {
            if (!TryParse(text, out PackageVersion v)) throw new FormatException("not a package version: '" + text + "'");
            return v;
        }

        public static bool TryParse(string text, out PackageVersion version)
        {
            version = default;
            if (string.IsNullOrWhiteSpace(text)) return false;
            string s = text.Trim();
            int plus = s.IndexOf('+');
            if (plus >= 0) s = s.Substring(0, plus); // build metadata does not order
            string pre = "";
            int dash = s.IndexOf('-');
            if (dash >= 0) { pre = s.Substring(dash + 1); s = s.Substring(0, dash); if (pre.Length == 0) return false; }
            string[] parts = s.Split('.');
            if (parts.Length < 1 || parts.Length > 3) return false;
            var n = new int[3];
            for (int i = 0; i < parts.Length; i++)
            {
                string p = parts[i];
                // Unity's own version: the last part may carry a release suffix (11f1, 0a9).
                if (i == parts.Length - 1 && i == 2 && pre.Length == 0)
                {
                    int k = 0;
                    while (k < p.Length && char.IsDigit(p[k])) k++;
                    if (k > 0 && k < p.Length)
                    {
                        string suffix = p.Substring(k);
                        if (!IsUnityRelease(suffix)) return false;
                        pre = UnityReleaseOrder(suffix);
                        p = p.Substring(0, k);
                    }
                }
                if (p.Length == 0 || !int.TryParse(p, System.Globalization.NumberStyles.None, null, out n[i])) return false;
            }
            version = new PackageVersion(n[0], n[1], n[2], pre, text.Trim());
            return true;
        }

        // Unity release suffixes: a(lpha) < b(eta) < f(inal) < p(atch). Encoded so that the SemVer prerelease
        // ordering gives that order, and a final release ties with the plain version ("6000.0.0f1" ~ "6000.0.0").
        static bool IsUnityRelease(string suffix) =>
            suffix.Length >= 2 && "abfp".IndexOf(suffix[0]) >= 0 && int.TryParse(suffix.Substring(1), out _);

        static string UnityReleaseOrder(string suffix)
        {
            switch (suffix[0])
            {
                case 'a': return "0-alpha." + suffix.Substring(1);
                case 'b': return "1-beta." + suffix.Substring(1);
                default: return ""; // f and p are releases
            }
        }

        public int CompareTo(PackageVersion other)
        {
            int c = Major.CompareTo(other.Major);
            if (c == 0) c = Minor.CompareTo(other.Minor);
            if (c == 0) c = Patch.CompareTo(other.Patch);
            if (c != 0) return c;
            if (Prerelease.Length == 0 || other.Prerelease.Length == 0)
                return (Prerelease.Length == 0 ? 1 : 0) - (other.Prerelease.Length == 0 ? 1 : 0);
            string[] a = Prerelease.Split('.'), b = other.Prerelease.Split('.');
            for (int i = 0; i < Math.Min(a.Length, b.Length); i++)
            {
                bool an = long.TryParse(a[i], out long ai), bn = long.TryParse(b[i], out long bi);
                if (an && bn) c = ai.CompareTo(bi);
                else if (an) c = -1;
                else if (bn) c = 1;
                else c = string.CompareOrdinal(a[i], b[i]);
                if (c != 0) return Math.Sign(c);
            }
            return a.Length.CompareTo(b.Length);
        }

        public static bool operator <(PackageVersion a, PackageVersion b) => a.CompareTo(b) < 0;
        public static bool operator >(PackageVersion a, PackageVersion b) => a.CompareTo(b) > 0;
        public static bool operator <=(PackageVersion a, PackageVersion b) => a.CompareTo(b) <= 0;
        public static bool operator >=(PackageVersion a, PackageVersion b) => a.CompareTo(b) >= 0;

        public override string ToString() => Text;

        /// <summary>
        /// Unity's versionDefines expression: empty = any version; <c>x</c> = x or newer; <c>[x,y]</c>, <c>(x,y)</c>,
        /// <c>[x,y)</c>, <c>(x,]</c> ... = an interval (an empty bound is open-ended); <c>[x]</c> = exactly x.
        /// </summary>
        public static bool Satisfies(string expression, PackageVersion v)
        {
            string e = (expression ?? "").Trim();
            if (e.Length == 0) return true;
            if (e[0] != '[' && e[0] != '(') return v >= Parse(e);
            char open = e[0], close = e[e.Length - 1];
            if (close != ']' && close != ')') throw new FormatException("bad version range '" + expression + "'");
            string inner = e.Substring(1, e.Length - 2);
            int comma = inner.IndexOf(',');
            if (comma < 0)
            {
                if (open != '[' || close != ']') throw new FormatException("bad version range '" + expression + "'");
                return v.CompareTo(Parse(inner)) == 0;
            }
            string lo = inner.Substring(0, comma).Trim(), hi = inner.Substring(comma + 1).Trim();
            if (lo.Length > 0)
            {
                int c = v.CompareTo(Parse(lo));
                if (c < 0 || (c == 0 && open == '(')) return false;
            }
            if (hi.Length > 0)
            {
                int c = v.CompareTo(Parse(hi));
                if (c > 0 || (c == 0 && close == ')')) return false;
            }
            return true;
        }

        public static PackageVersion Max(IEnumerable<PackageVersion> versions)
        {
            bool any = false;
            PackageVersion best = default;
            foreach (var v in versions)
                if (!any || v > best) { best = v; any = true; }
            if (!any) throw new ArgumentException("no versions");
            return best;
        }
    }
}
