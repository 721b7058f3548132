using System;
using System.Collections.Generic;
using System.Collections.Immutable;
using System.IO;
using System.Linq;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;
using Microsoft.CodeAnalysis.CSharp.Syntax;
using Microsoft.CodeAnalysis.Operations;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// Walks, with Roslyn's semantic model, every method reachable from the entry points Burst compiles (the job
    /// interface methods of each [BurstCompile] struct, [BurstCompile] static methods, and roots named by the
    /// caller), through calls, property and indexer accessors, user-defined operators and conversions and
    /// constructors, and reports what Burst rejects or this project forbids on the per-frame path, each with the
    /// call chain that reaches it. The rules follow Burst's C#/.NET subset
    /// (com.unity.burst@1.6.0-pre.2/Documentation~/docs, cited per rule below); 1.8's rules are a superset.
    /// </summary>
    public sealed class BurstWalker
    {
        public sealed class Violation
        {
            public string Rule, Detail, Location;
            public List<string> Chain;
            public override string ToString() => Rule + ": " + Detail + " at " + Location + "\n    via " + string.Join(" -> ", Chain);
        }

        readonly Compilation _compilation;
        readonly Dictionary<SyntaxTree, SemanticModel> _models = new Dictionary<SyntaxTree, SemanticModel>();
        readonly HashSet<IMethodSymbol> _visited = new HashSet<IMethodSymbol>(SymbolEqualityComparer.Default);
        public readonly List<Violation> Violations = new List<Violation>();
        public readonly List<string> Roots = new List<string>();
        /// <summary>Every source method walked, as Type.Method: what the walk covered.</summary>
        public readonly List<string> Walked = new List<string>();

        public BurstWalker(Compilation compilation) { _compilation = compilation; }

        // The compilation ------------------------------------------------------------------------------------

        public static readonly string[] UnityDefines =
            { "UNITY_5_3_OR_NEWER", "UNITY_2022_3_OR_NEWER", "UNITY_6000_0_OR_NEWER", "ENABLE_INPUT_SYSTEM" };

        /// <summary>C# 9 over the given sources, against .NET's reference assemblies and the given metadata (the
        /// Unity stubs). Compile errors are returned: a walk over code that does not compile proves nothing.</summary>
        public static CSharpCompilation Compile(IEnumerable<(string path, string text)> sources, IEnumerable<string> references)
        {
            var options = new CSharpParseOptions(LanguageVersion.CSharp9, DocumentationMode.None, SourceCodeKind.Regular, UnityDefines);
            var trees = sources.Select(s => CSharpSyntaxTree.ParseText(s.text, options, s.path)).ToList();
            var refs = ((string)AppContext.GetData("TRUSTED_PLATFORM_ASSEMBLIES")).Split(Path.PathSeparator)
                .Concat(references).Distinct().Select(p => (MetadataReference)MetadataReference.CreateFromFile(p)).ToList();
            return CSharpCompilation.Create("BurstWalk", trees, refs,
                new CSharpCompilationOptions(OutputKind.DynamicallyLinkedLibrary, allowUnsafe: true, nullableContextOptions: NullableContextOptions.Disable));
        }

        SemanticModel Model(SyntaxTree tree)
        {
            if (!_models.TryGetValue(tree, out var m)) _models[tree] = m = _compilation.GetSemanticModel(tree);
            return m;
        }

        // Attributes and entry points ------------------------------------------------------------------------

        static bool Has(ISymbol s, string ns, string name) =>
            s.GetAttributes().Any(a => a.AttributeClass != null && a.AttributeClass.Name == name && a.AttributeClass.ContainingNamespace.ToDisplayString() == ns);

        static bool IsBurstCompiled(ISymbol s) => Has(s, "Unity.Burst", "BurstCompileAttribute");
        static bool IsBurstDiscarded(ISymbol s) => Has(s, "Unity.Burst", "BurstDiscardAttribute");

        IEnumerable<INamedTypeSymbol> SourceTypes()
        {
            var stack = new Stack<INamespaceOrTypeSymbol>();
            stack.Push(_compilation.Assembly.GlobalNamespace);
            while (stack.Count > 0)
            {
                var n = stack.Pop();
                foreach (var m in n.GetMembers())
                    if (m is INamespaceOrTypeSymbol nt)
                    {
                        if (nt is INamedTypeSymbol t && t.Locations.Any(l => l.IsInSource)) yield return t;
                        stack.Push(nt);
                    }
            }
        }

        /// <summary>Burst's entry points in the sources: for each [BurstCompile] struct, the members of the
        /// Unity job interfaces it implements (IJob.Execute, IJobParallelFor.Execute, IAnimationJob.ProcessAnimation
        /// ...); and each [BurstCompile] static method of a [BurstCompile] type (a direct call).</summary>
        public List<IMethodSymbol> JobEntryPoints()
        {
            var roots = new List<IMethodSymbol>();
            foreach (var t in SourceTypes())
            {
                if (!IsBurstCompiled(t)) continue;
                if (t.TypeKind == TypeKind.Struct)
                    foreach (var i in t.AllInterfaces)
                    {
                        string ns = i.ContainingNamespace.ToDisplayString();
                        if (!ns.StartsWith("Unity", StringComparison.Ordinal)) continue; // IDisposable and the like are not jobs
                        foreach (var m in i.GetMembers().OfType<IMethodSymbol>())
                            if (t.FindImplementationForInterfaceMember(m) is IMethodSymbol impl) roots.Add(impl);
                    }
                foreach (var m in t.GetMembers().OfType<IMethodSymbol>())
                    if (m.IsStatic && IsBurstCompiled(m)) roots.Add(m);
            }
            return roots;
        }

        /// <summary>FloatMode.Fast lets Burst assume no NaN or infinity: it deletes the NaN guards the decode path
        /// relies on (OptimizationGuidelines.md, "FloatMode"), so it is forbidden everywhere.</summary>
        public List<string> FastFloatModes()
        {
            var found = new List<string>();
            foreach (var tree in _compilation.SyntaxTrees)
            {
                var model = Model(tree);
                foreach (var attr in tree.GetRoot().DescendantNodes().OfType<AttributeSyntax>())
                {
                    if (!(model.GetSymbolInfo(attr).Symbol is IMethodSymbol ctor) || ctor.ContainingType.Name != "BurstCompileAttribute") continue;
                    if (attr.ArgumentList == null) continue;
                    foreach (var arg in attr.ArgumentList.Arguments)
                    {
                        var value = model.GetConstantValue(arg.Expression);
                        var type = model.GetTypeInfo(arg.Expression).Type;
                        if (type?.Name == "FloatMode" && value.HasValue && type is INamedTypeSymbol e &&
                            e.GetMembers().OfType<IFieldSymbol>().Any(f => f.Name == "Fast" && Equals(f.ConstantValue, value.Value)))
                            found.Add(attr.ToString() + " at " + Where(attr));
                    }
                }
            }
            return found;
        }

        // The walk ---------------------------------------------------------------------------------------------

        public void Walk(IMethodSymbol root)
        {
            Roots.Add(Name(root));
            // A job struct is copied to native memory: every field must be unmanaged (CSharpLanguageSupport_Types.md,
            // "Struct types"), used or not.
            var job = root.ContainingType;
            if (job != null && job.TypeKind == TypeKind.Struct && IsBurstCompiled(job))
                foreach (var f in job.GetMembers().OfType<IFieldSymbol>())
                    if (!f.IsStatic && IsManaged(f.Type))
                        Report("managed type", "job field " + job.Name + "." + f.Name + " of type " + f.Type.ToDisplayString(),
                            f.DeclaringSyntaxReferences.FirstOrDefault()?.GetSyntax(), new List<string> { Name(root) });
            Visit(root, new List<string>());
        }

        static string Name(IMethodSymbol m)
        {
            string owner = m.ContainingType?.Name ?? "";
            switch (m.MethodKind)
            {
                case MethodKind.PropertyGet: return owner + "." + m.AssociatedSymbol?.Name + ".get";
                case MethodKind.PropertySet: return owner + "." + m.AssociatedSymbol?.Name + ".set";
                case MethodKind.Constructor: return "new " + owner;
                default:
                    return owner + "." + m.Name + "(" + string.Join(", ", m.Parameters.Select(p => p.Type.ToDisplayString(SymbolDisplayFormat.MinimallyQualifiedFormat))) + ")";
            }
        }

        static string Where(SyntaxNode node)
        {
            var span = node.GetLocation().GetLineSpan();
            return Path.GetFileName(span.Path) + ":" + (span.StartLinePosition.Line + 1);
        }

        void Report(string rule, string detail, SyntaxNode at, List<string> chain) =>
            Violations.Add(new Violation { Rule = rule, Detail = detail, Location = at != null ? Where(at) : "?", Chain = chain });

        void Visit(IMethodSymbol method, List<string> callers)
        {
            method = method.OriginalDefinition;
            if (!_visited.Add(method)) return;
            // [BurstDiscard] methods are left out of the Burst-compiled code (AdvancedUsages.md, "BurstDiscard").
            if (IsBurstDiscarded(method)) return;
            var chain = new List<string>(callers) { Name(method) };
            var decl = method.DeclaringSyntaxReferences.FirstOrDefault()?.GetSyntax();
            if (decl == null) return;
            Walked.Add(Name(method));

            // Signatures: managed parameter or return types (CSharpLanguageSupport_Types.md: no managed objects).
            foreach (var p in method.Parameters)
                if (IsManaged(p.Type)) Report("managed type", "parameter " + p.Name + " of type " + p.Type.ToDisplayString(), decl, chain);
            if (!method.ReturnsVoid && IsManaged(method.ReturnType)) Report("managed type", "returns " + method.ReturnType.ToDisplayString(), decl, chain);
            if (!method.IsStatic && method.ContainingType.IsReferenceType && method.MethodKind != MethodKind.Constructor)
                Report("managed type", "instance method of class " + method.ContainingType.ToDisplayString(), decl, chain);

            var model = Model(decl.SyntaxTree);
            IOperation body = null;
            switch (decl)
            {
                case BaseMethodDeclarationSyntax b: body = model.GetOperation(b); break;
                case AccessorDeclarationSyntax a: body = model.GetOperation(a); break;
                case ArrowExpressionClauseSyntax arrow: body = model.GetOperation(arrow); break;
                case LocalFunctionStatementSyntax lf: body = model.GetOperation(lf); break;
                default: body = model.GetOperation(decl); break;
            }
            if (body == null) return;
            foreach (var op in body.DescendantsAndSelf()) Check(op, chain);
        }

        static bool IsSpan(ITypeSymbol t) =>
            t is INamedTypeSymbol n && n.ContainingNamespace?.ToDisplayString() == "System" && (n.Name == "Span" || n.Name == "ReadOnlySpan");

        /// <summary>A managed type Burst cannot compile: a class, string, array, delegate or interface, or a struct
        /// holding one (CSharpLanguageSupport_Types.md); Span and ReadOnlySpan of unmanaged elements are fine, and
        /// char and decimal are unsupported primitives.</summary>
        public static bool IsManaged(ITypeSymbol t)
        {
            if (t == null) return false;
            if (t is ITypeParameterSymbol) return false; // instantiated with structs, checked at the call site
            if (t is IPointerTypeSymbol ptr) return IsManaged(ptr.PointedAtType);
            if (IsSpan(t)) return IsManaged(((INamedTypeSymbol)t).TypeArguments[0]);
            if (t.SpecialType == SpecialType.System_Char || t.SpecialType == SpecialType.System_Decimal) return true;
            if (t.IsReferenceType) return true;
            if (t.IsValueType && !t.IsUnmanagedType)
                return !(t is INamedTypeSymbol n && n.IsRefLikeType && IsSpan(t));
            return false;
        }

        static string Ns(ISymbol s) => s.ContainingNamespace?.ToDisplayString() ?? "";

        /// <summary>API outside the sources that Burst compiles: Unity.Mathematics, Unity.Burst, Unity.Collections
        /// and Unity's job and animation-stream types (HPC# by design); System.Math (CSharpLanguageSupport_Intrinsics.md,
        /// "System.Math": all but IEEERemainder and Round(double, int)) and MathF; IntPtr/UIntPtr, Interlocked,
        /// Volatile (same page); Span/ReadOnlySpan and Unsafe; static methods of the primitive types with an
        /// unmanaged signature (float.IsFinite ...). Everything else in System is managed .NET.</summary>
        public static bool IsBurstApi(IMethodSymbol m)
        {
            var type = m.ContainingType;
            string ns = Ns(type);
            if (ns.StartsWith("Unity.Mathematics", StringComparison.Ordinal) || ns.StartsWith("Unity.Burst", StringComparison.Ordinal) ||
                ns.StartsWith("Unity.Collections", StringComparison.Ordinal) || ns == "Unity.Jobs" || ns == "UnityEngine.Jobs" ||
                ns == "UnityEngine.Animations")
                return true;
            string full = type.OriginalDefinition.ToDisplayString();
            if (full == "System.Math")
                return !(m.Name == "IEEERemainder" || (m.Name == "Round" && m.Parameters.Length == 2 && m.Parameters[1].Type.SpecialType == SpecialType.System_Int32 &&
                                                       m.Parameters[0].Type.SpecialType == SpecialType.System_Double));
            if (full == "System.MathF" || full == "System.IntPtr" || full == "System.UIntPtr" || full == "System.Threading.Interlocked" ||
                full == "System.Threading.Volatile" || full == "System.Runtime.CompilerServices.Unsafe" ||
                full == "System.Span<T>" || full == "System.ReadOnlySpan<T>")
                return true;
            if (ns == "System" && type.SpecialType != SpecialType.None && type.IsValueType && m.IsStatic && type.SpecialType != SpecialType.System_Char &&
                type.SpecialType != SpecialType.System_Decimal)
                return true;
            return false;
        }

        void Call(IMethodSymbol target, SyntaxNode at, List<string> chain)
        {
            if (target == null) return;
            if (IsBurstDiscarded(target)) return;
            if (target.DeclaringSyntaxReferences.Length > 0 && _compilation.ContainsSyntaxTree(target.DeclaringSyntaxReferences[0].SyntaxTree))
            {
                Visit(target, chain);
                return;
            }
            if (SymbolEqualityComparer.Default.Equals(target.ContainingAssembly, _compilation.Assembly)) return; // implicit (default constructors)
            if (!IsBurstApi(target))
                Report("non-Burst API", "calls " + target.ContainingType.ToDisplayString() + "." + target.Name, at, chain);
            foreach (var ta in target.TypeArguments)
                if (IsManaged(ta)) Report("managed type", "type argument " + ta.ToDisplayString() + " of " + target.Name, at, chain);
            foreach (var p in target.Parameters)
                if (IsManaged(p.Type)) Report("managed type", target.Name + " takes " + p.Type.ToDisplayString(), at, chain);
            if (!target.ReturnsVoid && IsManaged(target.ReturnType))
                Report("managed type", target.Name + " returns " + target.ReturnType.ToDisplayString(), at, chain);
        }

        static bool IsStaticReadonlyArrayRead(IOperation arrayRef) =>
            arrayRef is IFieldReferenceOperation f && f.Field.IsStatic && f.Field.IsReadOnly && f.Field.Type is IArrayTypeSymbol;

        void Check(IOperation op, List<string> chain)
        {
            var at = op.Syntax;
            switch (op)
            {
                case IInvocationOperation inv:
                    foreach (var arg in inv.Arguments)
                        if (arg.ArgumentKind == ArgumentKind.ParamArray)
                            Report("params array", "params argument of " + inv.TargetMethod.Name + " allocates an array", at, chain);
                    if (inv.TargetMethod.Name == "GetType" && inv.TargetMethod.Parameters.Length == 0)
                        Report("reflection", "GetType()", at, chain);
                    // A constrained call on a struct type parameter (where T : struct, IFoo) does not box
                    // (CSharpLanguageSupport_Types.md, "Generic types"); its implementation is the instantiation's,
                    // which the walk cannot know here.
                    if (inv.Instance?.Type is ITypeParameterSymbol && inv.TargetMethod.ContainingType.TypeKind == TypeKind.Interface) break;
                    Call(inv.TargetMethod, at, chain);
                    break;
                case IPropertyReferenceOperation pr:
                {
                    // The accessor in use: a plain assignment's target is set, a compound one both, else get.
                    bool isTarget = op.Parent is IAssignmentOperation asg && asg.Target == op;
                    bool compound = op.Parent is ICompoundAssignmentOperation || op.Parent is IIncrementOrDecrementOperation;
                    if (!isTarget || compound) Call(pr.Property.GetMethod, at, chain);
                    if (isTarget || compound) Call(pr.Property.SetMethod, at, chain);
                    break;
                }
                case IObjectCreationOperation oc:
                    if (oc.Type != null && oc.Type.IsReferenceType) Report("managed allocation", "new " + oc.Type.ToDisplayString(), at, chain);
                    else Call(oc.Constructor, at, chain);
                    break;
                case IArrayCreationOperation ac:
                    Report("managed allocation", "new " + ac.Type?.ToDisplayString(), at, chain);
                    break;
                case IBinaryOperation b when b.OperatorMethod != null: Call(b.OperatorMethod, at, chain); break;
                case IUnaryOperation u when u.OperatorMethod != null: Call(u.OperatorMethod, at, chain); break;
                case ICompoundAssignmentOperation ca when ca.OperatorMethod != null: Call(ca.OperatorMethod, at, chain); break;
                case IIncrementOrDecrementOperation id when id.OperatorMethod != null: Call(id.OperatorMethod, at, chain); break;
                case IConversionOperation conv:
                    if (conv.Operand.Type != null && conv.Operand.Type.IsValueType && conv.Type != null && conv.Type.IsReferenceType)
                        Report("boxing", conv.Operand.Type.ToDisplayString() + " to " + conv.Type.ToDisplayString(), at, chain);
                    if (conv.OperatorMethod != null) Call(conv.OperatorMethod, at, chain);
                    break;
                // Exceptions: Burst has no catch, and a throw works only in the editor (CSharpLanguageSupport_Lang.md,
                // "Throw and Exceptions"); the project allows neither on the per-frame path, finally included.
                case IThrowOperation _: Report("exception", "throw", at, chain); break;
                case ITryOperation t:
                    Report("exception", t.Catches.Length > 0 ? "try/catch" : "try/finally", at, chain);
                    break;
                case IUsingOperation _: Report("exception", "using (a try/finally)", at, chain); break;
                case ILockOperation _: Report("managed type", "lock", at, chain); break;
                case IForEachLoopOperation fe:
                {
                    var ct = (fe.Collection as IConversionOperation)?.Operand.Type ?? fe.Collection.Type;
                    if (IsManaged(ct)) Report("managed collection", "foreach over " + ct?.ToDisplayString(), at, chain);
                    break;
                }
                case ITypeOfOperation t: Report("reflection", "typeof(" + t.TypeOperand.ToDisplayString() + ")", at, chain); break;
                case IInterpolatedStringOperation _: Report("managed allocation", "string interpolation", at, chain); break;
                case ILiteralOperation lit when lit.Type?.SpecialType == SpecialType.System_String:
                    Report("managed type", "string literal " + at, at, chain);
                    break;
                case IDelegateCreationOperation _:
                case IAnonymousFunctionOperation _:
                    Report("managed type", "delegate or lambda", at, chain);
                    break;
                case IFieldReferenceOperation f:
                {
                    var field = f.Field;
                    // Burst loads static readonly fields but stores to no static field (CSharpLanguageSupport_Lang.md);
                    // a mutable static is also shared state between jobs.
                    if (field.IsStatic && !field.IsReadOnly && !field.IsConst)
                        Report("static mutable field", field.ContainingType.Name + "." + field.Name, at, chain);
                    if (field.Type is IArrayTypeSymbol)
                    {
                        // A static readonly array may only be indexed directly (CSharpLanguageSupport_Types.md, "Array types").
                        bool indexed = op.Parent is IArrayElementReferenceOperation ae && ae.ArrayReference == op;
                        if (!(field.IsStatic && field.IsReadOnly && indexed))
                            Report("managed array", field.ContainingType.Name + "." + field.Name + (field.IsStatic && field.IsReadOnly ? " used other than by direct indexing" : ""), at, chain);
                    }
                    else if (IsManaged(field.Type) && !field.IsConst)
                        Report("managed type", "field " + field.ContainingType.Name + "." + field.Name + " of type " + field.Type.ToDisplayString(), at, chain);
                    break;
                }
                case IArrayElementReferenceOperation ae when !IsStaticReadonlyArrayRead(ae.ArrayReference):
                    if (!(ae.ArrayReference is IFieldReferenceOperation)) // fields are reported above
                        Report("managed array", "indexing " + ae.ArrayReference.Type?.ToDisplayString(), at, chain);
                    break;
                case IVariableDeclaratorOperation v when IsManaged(v.Symbol.Type):
                    Report("managed type", "local " + v.Symbol.Name + " of type " + v.Symbol.Type.ToDisplayString(), at, chain);
                    break;
                case ILocalFunctionOperation lf:
                    break; // walked where it is called
            }
        }
    }
}
