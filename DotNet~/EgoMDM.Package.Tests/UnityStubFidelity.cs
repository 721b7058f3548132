using System;
using System.Collections.Generic;
using System.Reflection;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// Compares an API surface with Unity's: each type and member must exist under the same fqn and with the same
    /// kind (a stub property where Unity has a field would let code compile here that differs in Unity, e.g. ref
    /// access or object initialisers), in the database or, for package namespaces, in package-api.txt.
    /// </summary>
    public static class UnityStubFidelity
    {
        public static List<string> Problems(IEnumerable<MemberInfo> surface, UnityApiDatabase db, PackageApiList packages)
        {
            var packageKinds = new Dictionary<string, string>(StringComparer.Ordinal);
            foreach (var e in packages.Entries) packageKinds[e.Fqn] = e.Kind;
            var problems = new List<string>();
            foreach (MemberInfo m in surface)
            {
                string fqn = UnityApiName.OfMember(m);
                string kind = UnityApiName.Kind(m);
                Type owner = m as Type ?? m.DeclaringType;
                if (PackageApiList.IsPackageNamespace(owner.Namespace))
                    problems.AddRange(Compare(fqn, kind, packageKinds.TryGetValue(fqn, out string k) ? k : null, "package-api.txt"));
                else if (kind == "type" && !db.TryGetKind(fqn, out _) && db.HasMembersOf(fqn))
                    continue; // a type the database knows only through its documented members
                else
                    problems.AddRange(Compare(fqn, kind, db.TryGetKind(fqn, out string dk) ? dk : null, "unity6-api.db"));
            }
            return problems;
        }

        public static IEnumerable<string> Compare(string fqn, string kind, string foundKind, string source)
        {
            if (foundKind == null)
                yield return "not in " + source + ": " + fqn + " (" + kind + ")";
            else if (foundKind != kind)
                yield return "kind differs: " + fqn + " is a " + kind + " in the stubs but a " + foundKind + " in " + source;
        }
    }
}
