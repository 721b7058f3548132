using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// Compares stub types with Unity's real API. A type of a package's namespace is looked up in the packages'
    /// sources (PackageApiIndex): same kind, static-ness, generic arity (part of the name), declaring assembly, and
    /// for each member the same kind, name, generic arity, parameter types, ref/out/in/params/this modifiers and
    /// optionality, return type, static-ness, accessors and field modifiers, on the type or one of its base types.
    /// Any other type is looked up in unity6-api.db, which records names, kinds and parameter types (by-ref as &amp;)
    /// but neither return types nor static-ness nor out vs ref (params_json has names only, returns_text is prose).
    /// </summary>
    public static class StubFidelity
    {
        /// <summary>Namespaces both the engine and a package declare types in: there a type the packages' sources
        /// lack is the engine's (NativeArray is in UnityEngine.CoreModule, NativeList in com.unity.collections).
        /// Everywhere else a package namespace is answered by its sources alone (the database's InputSystem pages
        /// are of another version).</summary>
        public static readonly HashSet<string> SharedWithEngine = new HashSet<string>(StringComparer.Ordinal)
        {
            "Unity.Collections", "Unity.Collections.LowLevel.Unsafe", "Unity.Jobs", "Unity.Burst",
            "UnityEngine", "UnityEngine.TestTools", "UnityEngine.XR", "UnityEditor",
        };

        /// <param name="stripPrefix">a namespace prefix to drop (the tests' mutants stand for real types)</param>
        /// <param name="assemblyOverride">the stub assembly to assume the types are in (tests only)</param>
        public static List<string> Problems(IEnumerable<Type> stubTypes, PackageApiIndex index, UnityApiDatabase db, string stripPrefix = null,
            string assemblyOverride = null)
        {
            var problems = new List<string>();
            foreach (Type t in stubTypes)
            {
                if (!ReflectedApi.IsVisible(t) || t.IsDefined(typeof(System.Runtime.CompilerServices.CompilerGeneratedAttribute), false)) continue;
                var stub = ReflectedApi.Of(t);
                if (stripPrefix != null) Strip(stub, stripPrefix);
                string ns = Rename(t.Namespace ?? "", stripPrefix);
                if (assemblyOverride != null) stub.Assembly = assemblyOverride;
                bool isStubAssembly = UnityAssemblies.Package.ContainsKey(stub.Assembly);
                if (index.Types.TryGetValue(stub.Fqn, out ApiType real))
                    problems.AddRange(ComparePackageType(stub, real, index, isStubAssembly));
                else if (index.NamespacePackages.TryGetValue(ns, out var packages) && !SharedWithEngine.Contains(ns))
                    problems.Add("not in the sources of " + string.Join(", ", packages) + ": " + stub.Kind + " " + stub.Fqn);
                else
                {
                    problems.AddRange(CompareEngineType(t, stripPrefix, db));
                    if (isStubAssembly && db.HasType(Rename(UnityApiName.OfType(t), stripPrefix)))
                    {
                        string expected = stub.Fqn.StartsWith("UnityEditor", StringComparison.Ordinal) ? "UnityEditor" : "UnityEngine";
                        if (stub.Assembly != expected)
                            problems.Add("wrong assembly: " + stub.Fqn + " is an engine type (" + expected + ") but stubbed in " + stub.Assembly);
                    }
                }
            }
            return problems;
        }

        static string Rename(string name, string stripPrefix) => stripPrefix == null ? name : name.Replace(stripPrefix, "");

        static void Strip(ApiType t, string prefix)
        {
            t.Fqn = t.Fqn.Replace(prefix, "");
            foreach (var list in t.Members.Values)
                foreach (var m in list)
                {
                    m.Owner = m.Owner.Replace(prefix, "");
                    m.Returns = m.Returns.Replace(prefix, "");
                    foreach (var p in m.Parameters) p.Type = p.Type.Replace(prefix, "");
                }
        }

        static IEnumerable<string> CompareEngineType(Type t, string stripPrefix, UnityApiDatabase db)
        {
            foreach (MemberInfo m in UnityApiSurface.Of(new[] { t }))
            {
                string fqn = Rename(UnityApiName.OfMember(m), stripPrefix);
                string kind = UnityApiName.Kind(m);
                if (m is Type && !db.TryGetKind(fqn, out _) && db.HasType(fqn)) continue; // documented by its members only
                // A delegate's constructor and Invoke/BeginInvoke/EndInvoke come from the runtime, never from the docs.
                if (!(m is Type) && m.DeclaringType != null && typeof(Delegate).IsAssignableFrom(m.DeclaringType)) continue;
                if (!db.TryGetKind(fqn, out string found))
                    yield return "not in unity6-api.db: " + fqn + " (" + kind + ")";
                else if (found != kind)
                    yield return "kind differs: " + fqn + " is a " + kind + " in the stubs but a " + found + " in unity6-api.db";
            }
        }

        /// <summary>The real type's members of that name, on it and its base types (nearest first).</summary>
        public static List<ApiMember> Lookup(ApiType real, string name, PackageApiIndex index)
        {
            var found = new List<ApiMember>();
            var seen = new HashSet<string>();
            var queue = new Queue<ApiType>();
            queue.Enqueue(real);
            while (queue.Count > 0)
            {
                var t = queue.Dequeue();
                if (!seen.Add(t.Fqn)) continue;
                if (t.Members.TryGetValue(name, out var list)) found.AddRange(list);
                if (name == ".ctor") break; // constructors are not inherited
                foreach (string b in t.Bases)
                    if (index.Types.TryGetValue(b, out var bt)) queue.Enqueue(bt);
            }
            return found;
        }

        static IEnumerable<string> ComparePackageType(ApiType stub, ApiType real, PackageApiIndex index, bool checkAssembly)
        {
            string where = real.Package + " (" + real.Assembly + ")";
            if (stub.Kind != real.Kind) yield return "kind differs: " + stub.Fqn + " is a " + stub.Kind + " in the stubs but a " + real.Kind + " in " + where;
            if (stub.Static != real.Static) yield return "static differs: " + stub.Fqn + " is " + (stub.Static ? "" : "not ") + "a static class in the stubs but " + (real.Static ? "" : "not ") + "in " + where;
            if (checkAssembly && stub.Assembly != real.Assembly)
                yield return "wrong assembly: " + stub.Fqn + " is stubbed in " + stub.Assembly + " but declared by " + where;
            if (stub.Kind == "delegate" || stub.Kind == "enum" && real.Kind != "enum") yield break;
            foreach (var list in stub.Members.Values)
                foreach (var m in list)
                {
                    var candidates = Lookup(real, m.Name, index);
                    if (candidates.Count == 0)
                    {
                        yield return "missing member: " + m + " is not in " + where;
                        continue;
                    }
                    var same = candidates.FirstOrDefault(c => c.Key == m.Key) ??
                               candidates.FirstOrDefault(c => c.Key.Contains("?") && LooseKey(c) == LooseKey(m));
                    if (same == null)
                    {
                        yield return "no such overload: " + m + " is not in " + where + "; it has: " + string.Join(" | ", candidates);
                        continue;
                    }
                    foreach (string d in m.Differences(same))
                        yield return "signature differs: " + m + " " + d + " (" + same + ")";
                }
        }

        /// <summary>The key with unresolved source names reduced to simple names, for matching only.</summary>
        static string LooseKey(ApiMember m)
        {
            if (m.Kind == "field" || m.Kind == "event" || (m.Kind == "property" && m.Parameters.Count == 0)) return m.Name;
            return m.Name + "``" + m.Arity + "(" + string.Join(",", m.Parameters.Select(p => ApiMember.Simplify(p.Type) + (p.Modifier == "ref" || p.Modifier == "out" || p.Modifier == "in" ? "&" : ""))) + ")";
        }
    }
}
