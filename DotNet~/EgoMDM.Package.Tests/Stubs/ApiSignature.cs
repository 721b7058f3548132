using System;
using System.Collections.Generic;
using System.Linq;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// A type or member of an API in one canonical form, written from reflection (the stubs) or from syntax (the
    /// packages' sources), so the two compare field by field. Type names are fully qualified with arity
    /// (<c>Unity.Sentis.Tensor`1</c>), nested types joined by '.', constructed types as
    /// <c>System.Span`1&lt;System.Single&gt;</c>, a type's generic parameters as <c>!0</c>, a method's as <c>!!0</c>.
    /// </summary>
    public sealed class ApiType
    {
        public string Fqn;        // Ns.Outer`1.Inner
        public string Kind;       // class, struct, interface, enum, delegate
        public bool Static;       // static class
        public string Assembly;   // the asmdef (real) or assembly (stub) that declares it
        public string Package;    // real only: the package it comes from
        public List<string> Bases = new List<string>(); // real only: resolved base class and interfaces
        public readonly Dictionary<string, List<ApiMember>> Members = new Dictionary<string, List<ApiMember>>(StringComparer.Ordinal);
        public bool HasExplicitInstanceConstructor; // real only, for the implicit default constructor

        public void Add(ApiMember m)
        {
            if (!Members.TryGetValue(m.Name, out var list)) Members[m.Name] = list = new List<ApiMember>();
            if (!list.Any(x => x.Key == m.Key)) list.Add(m);
        }
    }

    public sealed class ApiParameter
    {
        public string Modifier; // "", ref, out, in, params, this
        public string Type;
        public bool Optional;

        public override string ToString() => (Modifier.Length > 0 ? Modifier + " " : "") + Type + (Optional ? " = ..." : "");
    }

    public sealed class ApiMember
    {
        public string Owner;   // type fqn
        public string Name;    // .ctor, op_Addition, Item (indexer), or the member's name
        public string Kind;    // field, property, method, constructor, event
        public bool Static;
        public int Arity;      // generic method parameters
        public List<ApiParameter> Parameters = new List<ApiParameter>();
        public string Returns = "System.Void"; // field/property/event type, "ref T" for a ref return
        public string Accessors = "";          // property: "get", "set", "get;set"
        public string FieldModifier = "";      // field: "", readonly, const

        /// <summary>What overloads by: name, arity, parameter types (by-ref as &amp;), and for a conversion
        /// operator its return type.</summary>
        public string Key
        {
            get
            {
                if (Kind == "field" || Kind == "event" || (Kind == "property" && Parameters.Count == 0)) return Name;
                string k = Name + (Arity > 0 ? "``" + Arity : "") + "(" +
                           string.Join(",", Parameters.Select(p => p.Type + (p.Modifier == "ref" || p.Modifier == "out" || p.Modifier == "in" ? "&" : ""))) + ")";
                if (Name == "op_Implicit" || Name == "op_Explicit") k += "~" + Returns;
                return k;
            }
        }

        public override string ToString()
        {
            string head = (Static ? "static " : "") + Kind + " " + Owner + "." + Name + (Arity > 0 ? "<" + Arity + ">" : "");
            if (Kind == "method" || Kind == "constructor" || Parameters.Count > 0)
                head += "(" + string.Join(", ", Parameters) + ")";
            if (Kind != "constructor") head += " : " + Returns;
            if (Accessors.Length > 0) head += " { " + Accessors + " }";
            if (FieldModifier.Length > 0) head += " [" + FieldModifier + "]";
            return head;
        }

        /// <summary>How this (stub) member differs from a real one with the same key; empty when it does not.</summary>
        public List<string> Differences(ApiMember real)
        {
            var d = new List<string>();
            if (Kind != real.Kind) d.Add("is a " + Kind + " in the stub but a " + real.Kind + " in the package");
            if (Static != real.Static) d.Add(Static ? "is static in the stub but an instance member in the package" : "is an instance member in the stub but static in the package");
            if (!SameType(Returns, real.Returns)) d.Add((Kind == "method" ? "returns " : "has type ") + Returns + " in the stub but " + real.Returns + " in the package");
            for (int i = 0; i < Math.Min(Parameters.Count, real.Parameters.Count); i++)
            {
                var s = Parameters[i];
                var r = real.Parameters[i];
                if (s.Modifier != r.Modifier)
                    d.Add("parameter " + (i + 1) + " is '" + s.Modifier + "' in the stub but '" + r.Modifier + "' in the package");
                if (s.Optional && !r.Optional) d.Add("parameter " + (i + 1) + " is optional in the stub but required in the package");
            }
            if (Kind == "property")
                foreach (string acc in Accessors.Split(';', StringSplitOptions.RemoveEmptyEntries))
                    if (!real.Accessors.Split(';').Contains(acc)) d.Add("has a " + acc + " accessor the package's lacks");
            if (Kind == "field" && FieldModifier != real.FieldModifier)
                d.Add("is '" + FieldModifier + "' in the stub but '" + real.FieldModifier + "' in the package");
            return d;
        }

        /// <summary>A source name the index could not resolve (<c>?Name</c>) matches any type of that simple name.</summary>
        public static bool SameType(string stub, string real)
        {
            if (stub == real) return true;
            if (real.IndexOf('?') < 0) return false;
            return Simplify(stub) == Simplify(real);
        }

        /// <summary>Keeps only each name's last segment, so "?Foo&lt;System.Int32&gt;" and "Ns.Foo`1&lt;System.Int32&gt;" both read
        /// "Foo&lt;Int32&gt;": how names compare when the index could not resolve one of them.</summary>
        internal static string Simplify(string t)
        {
            var sb = new System.Text.StringBuilder();
            var token = new System.Text.StringBuilder();
            void Flush()
            {
                string s = token.ToString().TrimStart('?');
                int tick = s.IndexOf('`');
                if (tick >= 0) s = s.Substring(0, tick);
                int dot = s.LastIndexOf('.');
                sb.Append(dot >= 0 ? s.Substring(dot + 1) : s);
                token.Clear();
            }
            foreach (char c in t)
            {
                if (char.IsLetterOrDigit(c) || c == '.' || c == '_' || c == '`' || c == '?' || c == '!') token.Append(c);
                else { Flush(); sb.Append(c); }
            }
            Flush();
            return sb.ToString();
        }
    }
}
