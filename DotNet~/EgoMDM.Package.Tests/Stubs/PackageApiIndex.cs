using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Text.Json;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;
using Microsoft.CodeAnalysis.CSharp.Syntax;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// The public and protected API of the mirrored Unity packages, read from their C# sources with Roslyn's parser
    /// (syntax only: no compilation, so no references are needed): each type with its kind, the asmdef (assembly)
    /// and package that declare it, and each member's full signature. Type names in signatures are resolved to
    /// fully qualified names by C#'s lookup order as far as these sources need: generic parameters, nested types
    /// of the enclosing types, the enclosing namespaces, using directives and aliases, against the types of every
    /// indexed package, Unity's engine API (unity6-api.db) and the .NET types loaded here. A name that still does
    /// not resolve is kept as "?Name" and matches any type of that simple name (Unresolved counts them).
    /// Built once per test run.
    /// </summary>
    public sealed class PackageApiIndex
    {
        public readonly Dictionary<string, ApiType> Types = new Dictionary<string, ApiType>(StringComparer.Ordinal);
        /// <summary>Namespace -> the packages declaring public types in it.</summary>
        public readonly Dictionary<string, SortedSet<string>> NamespacePackages = new Dictionary<string, SortedSet<string>>(StringComparer.Ordinal);
        public int Files, Unresolved;
        /// <summary>The names that did not resolve, with how often.</summary>
        public readonly Dictionary<string, int> UnresolvedNames = new Dictionary<string, int>(StringComparer.Ordinal);

        string NoteUnresolved(string name)
        {
            lock (UnresolvedNames)
            {
                Unresolved++;
                UnresolvedNames[name] = UnresolvedNames.TryGetValue(name, out int n) ? n + 1 : 1;
            }
            return "?" + name;
        }
        public TimeSpan BuildTime, ParseTime, NamesTime;

        static PackageApiIndex _shared;
        static readonly object Gate = new object();

        public static PackageApiIndex Shared
        {
            get { lock (Gate) return _shared ?? (_shared = Build(UnityPackageMirror.Packages.Values, UnityApiDatabase.Shared.TypeNames)); }
        }

        // Parsed as Unity compiles them in the editor for Unity 6 (UNITY_EDITOR-only API counts as present: a
        // limitation, the stubs are compared for existence and signature, not for player availability).
        static readonly string[] Symbols =
        {
            "UNITY_EDITOR", "UNITY_5_3_OR_NEWER", "UNITY_2019_4_OR_NEWER", "UNITY_2020_3_OR_NEWER", "UNITY_2021_3_OR_NEWER",
            "UNITY_2022_3_OR_NEWER", "UNITY_2023_1_OR_NEWER", "UNITY_6000_0_OR_NEWER", "ENABLE_INPUT_SYSTEM",
            "UNITY_INCLUDE_TESTS", "ENABLE_UNITY_COLLECTIONS_CHECKS", "UNITY_64", "ENABLE_VR", "ENABLE_XR_MODULE",
        };

        /// <summary>The assemblies whose sources are indexed: runtime asmdefs, the Test Framework's editor side and
        /// the Input System's test fixture; no samples, package tests or other editor-only code.</summary>
        public static bool Indexed(string relativeFolder, AssemblyDefinition asmdef)
        {
            string f = "/" + relativeFolder + "/";
            if (f.Contains("/Samples~/") || f.Contains("/DocCodeSamples") || f.Contains("/DocCodeExamples")) return false;
            if (f.Contains("/Tests/") && !f.Contains("/Tests/TestFixture/")) return false;
            if (asmdef.IsEditorOnly && asmdef.Name != "UnityEditor.TestRunner") return false;
            return true;
        }

        /// <summary>A package asmdef's versionDefine as this project sees it: Unity 6000.0, the built-in modules
        /// and the mirrored packages installed, nothing else (no Oculus or uGUI packages).</summary>
        static bool VersionDefineHolds(AssemblyDefinition.VersionDefine v, HashSet<string> mirrored)
        {
            if (v.Resource == "Unity")
                return PackageVersion.TryParse((v.Expression ?? "").Trim('[', '(', ']', ')').Split(',')[0], out _) &&
                       PackageVersion.Satisfies(v.Expression, PackageVersion.Parse("6000.0"));
            return v.Resource.StartsWith("com.unity.modules.", StringComparison.Ordinal) || mirrored.Contains(v.Resource);
        }

        sealed class Source
        {
            public CompilationUnitSyntax Root;
            public string Assembly, Package;
        }

        /// <summary>Folders inside indexed assemblies that are skipped for speed: editor-only code the Input
        /// System keeps in its runtime assembly under #if UNITY_EDITOR, and Burst's SIMD intrinsics (3.7 MB of
        /// X86/Arm API that nothing here stubs). A stub of a type from there fails as "not in the sources".</summary>
        public static bool SkippedFolder(string relativePath) =>
            relativePath.Contains("/Editor/") || relativePath.Contains("/Intrinsics/");

        public static PackageApiIndex Build(IEnumerable<MirroredPackage> packages, IEnumerable<string> engineTypes)
        {
            var watch = Stopwatch.StartNew();
            var index = new PackageApiIndex();
            var files = new List<(string path, CSharpParseOptions options, string assembly, string package)>();
            var stubbedPackages = new HashSet<string>(UnityAssemblies.Package.Values.Where(v => v != null));
            var mirrored = new HashSet<string>(packages.Select(p => p.Name));
            foreach (var p in packages)
            {
                if (!stubbedPackages.Contains(p.Name)) continue; // e.g. Animation Rigging: a style reference only
                var asmdefs = Directory.GetFiles(p.Folder, "*.asmdef", SearchOption.AllDirectories)
                    .Select(f => AssemblyDefinition.Load(f, p.Folder)).ToList();
                foreach (var a in asmdefs)
                {
                    if (!Indexed(a.Folder, a)) continue;
                    var symbols = Symbols.Concat(a.VersionDefines.Where(v => VersionDefineHolds(v, mirrored)).Select(v => v.Define))
                        .Concat(new[] { "UNITY_TESTS_FRAMEWORK" });
                    var options = new CSharpParseOptions(LanguageVersion.Latest, DocumentationMode.None, SourceCodeKind.Regular, symbols);
                    string dir = Path.Combine(p.Folder, a.Folder);
                    var nested = asmdefs.Where(o => o != a && (o.Folder + "/").StartsWith(a.Folder + "/", StringComparison.Ordinal) && o.Folder != a.Folder)
                        .Select(o => Path.Combine(p.Folder, o.Folder) + Path.DirectorySeparatorChar).ToList();
                    foreach (string file in Directory.GetFiles(dir, "*.cs", SearchOption.AllDirectories))
                    {
                        if (nested.Any(n => file.StartsWith(n, StringComparison.Ordinal))) continue;
                        if (SkippedFolder("/" + Path.GetRelativePath(dir, file).Replace('\\', '/'))) continue;
                        files.Add((file, options, a.Name, p.Name));
                    }
                }
            }
            var parsed = new Source[files.Count];
            System.Threading.Tasks.Parallel.For(0, files.Count, i =>
            {
                var f = files[i];
                var tree = CSharpSyntaxTree.ParseText(File.ReadAllText(f.path), f.options, f.path);
                parsed[i] = new Source { Root = (CompilationUnitSyntax)tree.GetRoot(), Assembly = f.assembly, Package = f.package };
            });
            var sources = parsed.ToList();
            index.ParseTime = watch.Elapsed;
            index.Files = sources.Count;

            // Pass 1: every declared type, so that pass 2 can resolve names against all of them.
            var known = new TypeNames(engineTypes);
            index.NamesTime = watch.Elapsed - index.ParseTime;
            foreach (var s in sources) index.Declare(s, known);
            // Pass 2: members, with their signatures resolved.
            foreach (var s in sources) index.Members(s, known);
            foreach (var t in index.Types.Values)
                if (t.Kind == "class" && !t.Static && !t.HasExplicitInstanceConstructor)
                    t.Add(new ApiMember { Owner = t.Fqn, Name = ".ctor", Kind = "constructor", Returns = "" }); // the implicit default one
            index.BuildTime = watch.Elapsed;
            return index;
        }

        /// <summary>Type names a signature may refer to, and what kind of type each is where known.</summary>
        sealed class TypeNames
        {
            public readonly HashSet<string> All = new HashSet<string>(StringComparer.Ordinal);
            public readonly HashSet<string> ReferenceTypes = new HashSet<string>(StringComparer.Ordinal);

            public TypeNames(IEnumerable<string> engine)
            {
                foreach (string e in engine) All.Add(e);
                foreach (var asm in AppDomain.CurrentDomain.GetAssemblies())
                {
                    Type[] types;
                    try { types = asm.GetExportedTypes(); } catch { continue; }
                    foreach (var t in types)
                        if (t.Namespace != null && (t.Namespace.StartsWith("System", StringComparison.Ordinal) || t.Namespace.StartsWith("NUnit", StringComparison.Ordinal)))
                        {
                            string n = ReflectedApi.TypeFqn(t);
                            All.Add(n);
                            if (!t.IsValueType) ReferenceTypes.Add(n);
                        }
                }
            }
        }

        /// <summary>Where a name is looked up: enclosing namespaces, usings, aliases, enclosing types, generics.</summary>
        sealed class Scope
        {
            public string Namespace = "";
            public List<string> Usings = new List<string>();
            public Dictionary<string, NameSyntax> Aliases = new Dictionary<string, NameSyntax>(StringComparer.Ordinal);
            public List<string> EnclosingTypes = new List<string>(); // innermost last
            public Dictionary<string, string> TypeParameters = new Dictionary<string, string>(StringComparer.Ordinal);
            public Dictionary<string, string> MethodTypeParameters = new Dictionary<string, string>(StringComparer.Ordinal);
            public int OuterTypeParameterCount;

            public Scope Clone() => new Scope
            {
                Namespace = Namespace, Usings = new List<string>(Usings), Aliases = new Dictionary<string, NameSyntax>(Aliases),
                EnclosingTypes = new List<string>(EnclosingTypes), TypeParameters = new Dictionary<string, string>(TypeParameters),
                MethodTypeParameters = new Dictionary<string, string>(MethodTypeParameters), OuterTypeParameterCount = OuterTypeParameterCount,
            };
        }

        static void AddUsings(Scope scope, SyntaxList<UsingDirectiveSyntax> usings)
        {
            foreach (var u in usings)
            {
                // using static T brings T's nested types into scope, which a T-prefixed lookup finds.
                if (u.Alias != null) scope.Aliases[u.Alias.Name.Identifier.ValueText] = u.Name;
                else if (u.Name != null) scope.Usings.Add(u.Name.ToString().Replace("global::", ""));
            }
        }

        static string TypeName(BaseTypeDeclarationSyntax t)
        {
            int arity = t is TypeDeclarationSyntax td && td.TypeParameterList != null ? td.TypeParameterList.Parameters.Count : 0;
            return t.Identifier.ValueText + (arity > 0 ? "`" + arity : "");
        }

        static bool IsVisible(SyntaxTokenList modifiers, bool inInterface)
        {
            bool isPrivate = modifiers.Any(SyntaxKind.PrivateKeyword), isInternal = modifiers.Any(SyntaxKind.InternalKeyword);
            bool isPublic = modifiers.Any(SyntaxKind.PublicKeyword), isProtected = modifiers.Any(SyntaxKind.ProtectedKeyword);
            if (isPublic) return true;
            if (isProtected) return !isPrivate; // protected, protected internal; not private protected
            if (inInterface) return !isPrivate && !isInternal;
            return false;
        }

        // Pass 1 ---------------------------------------------------------------------------------------------

        void Declare(Source s, TypeNames known)
        {
            void Walk(SyntaxNode node, string ns, string outer, bool visible)
            {
                foreach (var child in node.ChildNodes())
                {
                    switch (child)
                    {
                        case BaseNamespaceDeclarationSyntax n:
                            Walk(n, (ns.Length > 0 ? ns + "." : "") + n.Name.ToString(), null, true);
                            break;
                        case BaseTypeDeclarationSyntax t:
                        {
                            bool inInterface = node is InterfaceDeclarationSyntax;
                            bool v = visible && (outer == null ? t.Modifiers.Any(SyntaxKind.PublicKeyword) : IsVisible(t.Modifiers, inInterface));
                            string fqn = (outer ?? (ns.Length > 0 ? ns : null)) is string prefix ? prefix + "." + TypeName(t) : TypeName(t);
                            known.All.Add(fqn);
                            if (!(t is StructDeclarationSyntax) && !(t is EnumDeclarationSyntax) &&
                                !(t is RecordDeclarationSyntax r && r.ClassOrStructKeyword.IsKind(SyntaxKind.StructKeyword)))
                                known.ReferenceTypes.Add(fqn);
                            if (v) DeclareType(fqn, t, s, ns);
                            if (t is TypeDeclarationSyntax) Walk(t, ns, fqn, v);
                            break;
                        }
                        case DelegateDeclarationSyntax d:
                        {
                            int arity = d.TypeParameterList?.Parameters.Count ?? 0;
                            string fqn = (outer ?? ns) + "." + d.Identifier.ValueText + (arity > 0 ? "`" + arity : "");
                            known.All.Add(fqn);
                            known.ReferenceTypes.Add(fqn);
                            bool v = visible && (outer == null ? d.Modifiers.Any(SyntaxKind.PublicKeyword) : IsVisible(d.Modifiers, false));
                            if (v && !Types.ContainsKey(fqn))
                            {
                                Types[fqn] = new ApiType { Fqn = fqn, Kind = "delegate", Assembly = s.Assembly, Package = s.Package };
                                NoteNamespace(ns, s.Package);
                            }
                            break;
                        }
                    }
                }
            }
            Walk(s.Root, "", null, true);
        }

        void NoteNamespace(string ns, string package)
        {
            if (!NamespacePackages.TryGetValue(ns, out var set)) NamespacePackages[ns] = set = new SortedSet<string>(StringComparer.Ordinal);
            set.Add(package);
        }

        void DeclareType(string fqn, BaseTypeDeclarationSyntax t, Source s, string ns)
        {
            string kind = t is EnumDeclarationSyntax ? "enum" : t is StructDeclarationSyntax ? "struct" : t is InterfaceDeclarationSyntax ? "interface" :
                t is RecordDeclarationSyntax r && r.ClassOrStructKeyword.IsKind(SyntaxKind.StructKeyword) ? "struct" : "class";
            if (!Types.TryGetValue(fqn, out var type))
            {
                Types[fqn] = type = new ApiType { Fqn = fqn, Kind = kind, Assembly = s.Assembly, Package = s.Package };
                NoteNamespace(ns, s.Package);
            }
            if (t.Modifiers.Any(SyntaxKind.StaticKeyword)) type.Static = true; // one partial part says it for all
        }

        // Pass 2 ---------------------------------------------------------------------------------------------

        void Members(Source s, TypeNames known)
        {
            var root = new Scope();
            AddUsings(root, s.Root.Usings);
            void Walk(SyntaxNode node, Scope scope)
            {
                foreach (var child in node.ChildNodes())
                {
                    switch (child)
                    {
                        case BaseNamespaceDeclarationSyntax n:
                        {
                            var inner = scope.Clone();
                            inner.Namespace = (scope.Namespace.Length > 0 ? scope.Namespace + "." : "") + n.Name.ToString();
                            AddUsings(inner, n.Usings);
                            Walk(n, inner);
                            break;
                        }
                        case BaseTypeDeclarationSyntax t:
                        {
                            string outer = scope.EnclosingTypes.Count > 0 ? scope.EnclosingTypes[scope.EnclosingTypes.Count - 1] : (scope.Namespace.Length > 0 ? scope.Namespace : null);
                            string fqn = outer != null ? outer + "." + TypeName(t) : TypeName(t);
                            var inner = scope.Clone();
                            inner.EnclosingTypes.Add(fqn);
                            if (t is TypeDeclarationSyntax td && td.TypeParameterList != null)
                            {
                                foreach (var tp in td.TypeParameterList.Parameters)
                                    inner.TypeParameters[tp.Identifier.ValueText] = "!" + inner.OuterTypeParameterCount++;
                            }
                            if (Types.TryGetValue(fqn, out var type)) TypeMembers(type, t, inner, known);
                            if (t is TypeDeclarationSyntax) Walk(t, inner);
                            break;
                        }
                    }
                }
            }
            Walk(s.Root, root);
        }

        void TypeMembers(ApiType type, BaseTypeDeclarationSyntax t, Scope scope, TypeNames known)
        {
            if (t.BaseList != null)
                foreach (var b in t.BaseList.Types)
                {
                    string name = Resolve(b.Type, scope, known);
                    int lt = name.IndexOf('<');
                    type.Bases.Add(lt >= 0 ? name.Substring(0, lt) : name);
                }
            if (t is EnumDeclarationSyntax e)
            {
                foreach (var m in e.Members)
                    type.Add(new ApiMember { Owner = type.Fqn, Name = m.Identifier.ValueText, Kind = "field", Static = true, Returns = type.Fqn, FieldModifier = "const" });
                return;
            }
            var td = (TypeDeclarationSyntax)t;
            bool inInterface = t is InterfaceDeclarationSyntax;
            foreach (var member in td.Members)
            {
                if (member is ConstructorDeclarationSyntax c && !c.Modifiers.Any(SyntaxKind.StaticKeyword)) type.HasExplicitInstanceConstructor = true;
                if (member is BaseTypeDeclarationSyntax || member is DelegateDeclarationSyntax) continue;
                if (!IsVisible(member.Modifiers, inInterface)) continue;
                bool isStatic = member.Modifiers.Any(SyntaxKind.StaticKeyword) || member.Modifiers.Any(SyntaxKind.ConstKeyword);
                switch (member)
                {
                    case FieldDeclarationSyntax f:
                        foreach (var v in f.Declaration.Variables)
                            type.Add(new ApiMember
                            {
                                Owner = type.Fqn, Name = v.Identifier.ValueText, Kind = "field", Static = isStatic,
                                Returns = Resolve(f.Declaration.Type, scope, known),
                                FieldModifier = f.Modifiers.Any(SyntaxKind.ConstKeyword) ? "const" : f.Modifiers.Any(SyntaxKind.ReadOnlyKeyword) ? "readonly" : "",
                            });
                        break;
                    case EventFieldDeclarationSyntax ef:
                        foreach (var v in ef.Declaration.Variables)
                            type.Add(new ApiMember { Owner = type.Fqn, Name = v.Identifier.ValueText, Kind = "event", Static = isStatic, Returns = Resolve(ef.Declaration.Type, scope, known) });
                        break;
                    case EventDeclarationSyntax ev when ev.ExplicitInterfaceSpecifier == null:
                        type.Add(new ApiMember { Owner = type.Fqn, Name = ev.Identifier.ValueText, Kind = "event", Static = isStatic, Returns = Resolve(ev.Type, scope, known) });
                        break;
                    case PropertyDeclarationSyntax p when p.ExplicitInterfaceSpecifier == null:
                        type.Add(new ApiMember
                        {
                            Owner = type.Fqn, Name = p.Identifier.ValueText, Kind = "property", Static = isStatic,
                            Returns = Resolve(p.Type, scope, known), Accessors = Accessors(p.AccessorList, p.ExpressionBody != null, inInterface),
                        });
                        break;
                    case IndexerDeclarationSyntax ix when ix.ExplicitInterfaceSpecifier == null:
                        type.Add(new ApiMember
                        {
                            Owner = type.Fqn, Name = "Item", Kind = "property", Static = false, Returns = Resolve(ix.Type, scope, known),
                            Parameters = Parameters(ix.ParameterList.Parameters, scope, known), Accessors = Accessors(ix.AccessorList, ix.ExpressionBody != null, inInterface),
                        });
                        break;
                    case MethodDeclarationSyntax m when m.ExplicitInterfaceSpecifier == null:
                    {
                        var ms = scope.Clone();
                        int arity = m.TypeParameterList?.Parameters.Count ?? 0;
                        if (arity > 0)
                            for (int i = 0; i < arity; i++) ms.MethodTypeParameters[m.TypeParameterList.Parameters[i].Identifier.ValueText] = "!!" + i;
                        type.Add(new ApiMember
                        {
                            Owner = type.Fqn, Name = m.Identifier.ValueText, Kind = "method", Static = isStatic, Arity = arity,
                            Parameters = Parameters(m.ParameterList.Parameters, ms, known), Returns = Resolve(m.ReturnType, ms, known),
                        });
                        break;
                    }
                    case ConstructorDeclarationSyntax ctor when !isStatic:
                        type.Add(new ApiMember { Owner = type.Fqn, Name = ".ctor", Kind = "constructor", Parameters = Parameters(ctor.ParameterList.Parameters, scope, known), Returns = "" });
                        break;
                    case OperatorDeclarationSyntax op:
                        type.Add(new ApiMember
                        {
                            Owner = type.Fqn, Name = OperatorName(op), Kind = "method", Static = true,
                            Parameters = Parameters(op.ParameterList.Parameters, scope, known), Returns = Resolve(op.ReturnType, scope, known),
                        });
                        break;
                    case ConversionOperatorDeclarationSyntax conv:
                        type.Add(new ApiMember
                        {
                            Owner = type.Fqn, Name = conv.ImplicitOrExplicitKeyword.IsKind(SyntaxKind.ImplicitKeyword) ? "op_Implicit" : "op_Explicit",
                            Kind = "method", Static = true, Parameters = Parameters(conv.ParameterList.Parameters, scope, known), Returns = Resolve(conv.Type, scope, known),
                        });
                        break;
                }
            }
        }

        static string Accessors(AccessorListSyntax list, bool expressionBodied, bool inInterface)
        {
            if (list == null) return expressionBodied ? "get" : "";
            var acc = new List<string>();
            foreach (var a in list.Accessors)
            {
                if (a.Modifiers.Any(SyntaxKind.PrivateKeyword) || (a.Modifiers.Any(SyntaxKind.InternalKeyword) && !a.Modifiers.Any(SyntaxKind.ProtectedKeyword))) continue;
                if (a.Keyword.IsKind(SyntaxKind.GetKeyword)) acc.Add("get");
                else if (a.Keyword.IsKind(SyntaxKind.SetKeyword) || a.Keyword.IsKind(SyntaxKind.InitKeyword)) acc.Add("set");
            }
            return string.Join(";", acc);
        }

        static string OperatorName(OperatorDeclarationSyntax op)
        {
            bool unary = op.ParameterList.Parameters.Count == 1;
            switch (op.OperatorToken.Kind())
            {
                case SyntaxKind.PlusToken: return unary ? "op_UnaryPlus" : "op_Addition";
                case SyntaxKind.MinusToken: return unary ? "op_UnaryNegation" : "op_Subtraction";
                case SyntaxKind.AsteriskToken: return "op_Multiply";
                case SyntaxKind.SlashToken: return "op_Division";
                case SyntaxKind.PercentToken: return "op_Modulus";
                case SyntaxKind.AmpersandToken: return "op_BitwiseAnd";
                case SyntaxKind.BarToken: return "op_BitwiseOr";
                case SyntaxKind.CaretToken: return "op_ExclusiveOr";
                case SyntaxKind.LessThanLessThanToken: return "op_LeftShift";
                case SyntaxKind.GreaterThanGreaterThanToken: return "op_RightShift";
                case SyntaxKind.GreaterThanGreaterThanGreaterThanToken: return "op_UnsignedRightShift";
                case SyntaxKind.EqualsEqualsToken: return "op_Equality";
                case SyntaxKind.ExclamationEqualsToken: return "op_Inequality";
                case SyntaxKind.LessThanToken: return "op_LessThan";
                case SyntaxKind.GreaterThanToken: return "op_GreaterThan";
                case SyntaxKind.LessThanEqualsToken: return "op_LessThanOrEqual";
                case SyntaxKind.GreaterThanEqualsToken: return "op_GreaterThanOrEqual";
                case SyntaxKind.ExclamationToken: return "op_LogicalNot";
                case SyntaxKind.TildeToken: return "op_OnesComplement";
                case SyntaxKind.PlusPlusToken: return "op_Increment";
                case SyntaxKind.MinusMinusToken: return "op_Decrement";
                case SyntaxKind.TrueKeyword: return "op_True";
                case SyntaxKind.FalseKeyword: return "op_False";
                default: return "op_" + op.OperatorToken.Kind();
            }
        }

        List<ApiParameter> Parameters(SeparatedSyntaxList<ParameterSyntax> ps, Scope scope, TypeNames known)
        {
            var list = new List<ApiParameter>();
            foreach (var p in ps)
            {
                string mod = "";
                if (p.Modifiers.Any(SyntaxKind.OutKeyword)) mod = "out";
                else if (p.Modifiers.Any(SyntaxKind.RefKeyword)) mod = p.Modifiers.Any(SyntaxKind.ReadOnlyKeyword) ? "in" : "ref";
                else if (p.Modifiers.Any(SyntaxKind.InKeyword)) mod = "in";
                else if (p.Modifiers.Any(SyntaxKind.ParamsKeyword)) mod = "params";
                else if (p.Modifiers.Any(SyntaxKind.ThisKeyword)) mod = "this";
                list.Add(new ApiParameter { Modifier = mod, Type = Resolve(p.Type, scope, known), Optional = p.Default != null });
            }
            return list;
        }

        // Name resolution --------------------------------------------------------------------------------------

        static readonly Dictionary<string, string> Predefined = new Dictionary<string, string>
        {
            ["bool"] = "System.Boolean", ["byte"] = "System.Byte", ["sbyte"] = "System.SByte", ["char"] = "System.Char",
            ["short"] = "System.Int16", ["ushort"] = "System.UInt16", ["int"] = "System.Int32", ["uint"] = "System.UInt32",
            ["long"] = "System.Int64", ["ulong"] = "System.UInt64", ["float"] = "System.Single", ["double"] = "System.Double",
            ["decimal"] = "System.Decimal", ["string"] = "System.String", ["object"] = "System.Object", ["void"] = "System.Void",
            ["nint"] = "System.IntPtr", ["nuint"] = "System.UIntPtr", ["dynamic"] = "System.Object",
        };

        string Resolve(TypeSyntax type, Scope scope, TypeNames known)
        {
            switch (type)
            {
                case null: return "?";
                case PredefinedTypeSyntax p: return Predefined.TryGetValue(p.Keyword.ValueText, out string n) ? n : "?" + p;
                case ArrayTypeSyntax a:
                    return Resolve(a.ElementType, scope, known) + string.Concat(a.RankSpecifiers.Select(r => "[" + new string(',', r.Rank - 1) + "]"));
                case PointerTypeSyntax ptr: return Resolve(ptr.ElementType, scope, known) + "*";
                case RefTypeSyntax r: return (r.ReadOnlyKeyword.IsKind(SyntaxKind.ReadOnlyKeyword) ? "ref readonly " : "ref ") + Resolve(r.Type, scope, known);
                case ScopedTypeSyntax sc: return Resolve(sc.Type, scope, known);
                case NullableTypeSyntax nt:
                {
                    string inner = Resolve(nt.ElementType, scope, known);
                    // string? in a nullable context is string; int? is Nullable<int>.
                    return known.ReferenceTypes.Contains(inner) ? inner : "System.Nullable`1<" + inner + ">";
                }
                case TupleTypeSyntax tt:
                    return "System.ValueTuple`" + tt.Elements.Count + "<" + string.Join(",", tt.Elements.Select(e => Resolve(e.Type, scope, known))) + ">";
                case AliasQualifiedNameSyntax aq: return ResolveName(aq.Name, scope, known, fromRoot: true);
                case NameSyntax name: return ResolveName(name, scope, known, fromRoot: false);
                default: return NoteUnresolved(type.ToString());
            }
        }

        string ResolveName(NameSyntax name, Scope scope, TypeNames known, bool fromRoot, bool note = true)
        {
            if (name is QualifiedNameSyntax q)
            {
                // Left part: a type (then Right is nested in it) or a namespace.
                string leftText = q.Left.ToString().Replace("global::", "");
                string left = ResolveName(q.Left, scope, known, fromRoot, note: false); // often a namespace
                var (rightName, rightArgs) = Simple(q.Right, scope, known);
                if (!left.StartsWith("?", StringComparison.Ordinal))
                {
                    SplitArgs(left, out string leftDef, out string leftArgs);
                    string nested = leftDef + "." + rightName;
                    if (known.All.Contains(nested)) return WithArgs(nested, Join(leftArgs, rightArgs));
                }
                foreach (string ns in NamespaceCandidates(leftText, scope, fromRoot))
                    if (known.All.Contains(ns + "." + rightName)) return WithArgs(ns + "." + rightName, rightArgs);
                return NoteUnresolved(WithArgs(leftText + "." + rightName, rightArgs));
            }
            var (simple, args) = Simple((SimpleNameSyntax)name, scope, known);
            if (!fromRoot && args.Length == 0)
            {
                if (scope.MethodTypeParameters.TryGetValue(simple, out string mp)) return mp;
                if (scope.TypeParameters.TryGetValue(simple, out string tp)) return tp;
            }
            if (fromRoot) return known.All.Contains(simple) ? WithArgs(simple, args) : note ? NoteUnresolved(WithArgs(simple, args)) : "?" + WithArgs(simple, args);
            for (int i = scope.EnclosingTypes.Count - 1; i >= 0; i--)
            {
                string candidate = scope.EnclosingTypes[i] + "." + simple;
                if (known.All.Contains(candidate))
                {
                    // A nested type of a generic enclosing type carries the enclosing type's parameters.
                    string outerArgs = string.Join(",", Enumerable.Range(0, CountOuterParameters(scope.EnclosingTypes[i])).Select(k => "!" + k));
                    return WithArgs(candidate, Join(outerArgs, args));
                }
            }
            foreach (string ns in Prefixes(scope.Namespace))
            {
                string candidate = ns.Length > 0 ? ns + "." + simple : simple;
                if (known.All.Contains(candidate)) return WithArgs(candidate, args);
            }
            foreach (string u in scope.Usings)
                if (known.All.Contains(u + "." + simple)) return WithArgs(u + "." + simple, args);
            if (args.Length == 0 && scope.Aliases.TryGetValue(simple, out NameSyntax target))
                return ResolveName(target, new Scope { Namespace = "" }, known, fromRoot: false);
            return note ? NoteUnresolved(WithArgs(simple, args)) : "?" + WithArgs(simple, args);
        }

        static int CountOuterParameters(string fqn)
        {
            // Ns.A`1.B`2 -> 3 parameters in scope inside B.
            int count = 0;
            foreach (string part in fqn.Split('.'))
            {
                int tick = part.IndexOf('`');
                if (tick >= 0 && int.TryParse(part.Substring(tick + 1), out int a)) count += a;
            }
            return count;
        }

        (string name, string args) Simple(SimpleNameSyntax s, Scope scope, TypeNames known)
        {
            if (s is GenericNameSyntax g)
                return (g.Identifier.ValueText + "`" + g.TypeArgumentList.Arguments.Count,
                    string.Join(",", g.TypeArgumentList.Arguments.Select(a => Resolve(a, scope, known))));
            return (s.Identifier.ValueText, "");
        }

        static IEnumerable<string> NamespaceCandidates(string leftText, Scope scope, bool fromRoot)
        {
            yield return leftText;
            if (fromRoot) yield break;
            foreach (string ns in Prefixes(scope.Namespace))
                if (ns.Length > 0) yield return ns + "." + leftText;
            foreach (string u in scope.Usings) yield return u + "." + leftText;
            string first = leftText.Split('.')[0];
            if (scope.Aliases.TryGetValue(first, out NameSyntax alias))
                yield return alias.ToString().Replace("global::", "") + leftText.Substring(first.Length);
        }

        static IEnumerable<string> Prefixes(string ns)
        {
            string s = ns;
            while (true)
            {
                yield return s;
                if (s.Length == 0) yield break;
                int dot = s.LastIndexOf('.');
                s = dot < 0 ? "" : s.Substring(0, dot);
            }
        }

        static void SplitArgs(string t, out string def, out string args)
        {
            int lt = t.IndexOf('<');
            if (lt < 0) { def = t; args = ""; return; }
            def = t.Substring(0, lt);
            args = t.Substring(lt + 1, t.Length - lt - 2);
        }

        static string Join(string a, string b) => a.Length == 0 ? b : b.Length == 0 ? a : a + "," + b;

        static string WithArgs(string def, string args) => args.Length == 0 ? def : def + "<" + args + ">";
    }
}
