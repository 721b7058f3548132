using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using Microsoft.CodeAnalysis;
using NUnit.Framework;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// What Burst compiles must be Burst-compatible: every method reachable from a [BurstCompile] job's entry point
    /// in Runtime/ (Core and Unity), and the core's decode path (PoseDecoder.Decode, which the IK/decode job calls),
    /// checked by BurstWalker. The synthetic sources below hold one violation of each kind, so each rule is shown
    /// to fail.
    /// </summary>
    public class BurstCompatibilityTests
    {
        static IEnumerable<(string, string)> Sources(string folder, string exclude = null)
        {
            foreach (string f in Directory.GetFiles(Path.Combine(PackageRoot.Path, folder), "*.cs", SearchOption.AllDirectories))
            {
                string rel = Path.GetRelativePath(PackageRoot.Path, f).Replace('\\', '/');
                if (exclude != null && rel.StartsWith(exclude, StringComparison.Ordinal)) continue;
                yield return (f, File.ReadAllText(f));
            }
        }

        static CSharpCompilationAndWalker _real;

        sealed class CSharpCompilationAndWalker
        {
            public Compilation Compilation;
            public BurstWalker Walker;
            public List<IMethodSymbol> Jobs;
            public TimeSpan Time;
        }

        static CSharpCompilationAndWalker Real()
        {
            if (_real != null) return _real;
            var watch = System.Diagnostics.Stopwatch.StartNew();
            var sources = Sources("Runtime").ToList(); // Runtime/Core and Runtime/Unity: one walk over both
            var stubs = UnityStubFidelityTests.StubAssemblies().Select(a => a.Location);
            var compilation = BurstWalker.Compile(sources, stubs);
            var walker = new BurstWalker(compilation);
            var jobs = walker.JobEntryPoints();
            foreach (var j in jobs) walker.Walk(j);
            var decoder = compilation.GetTypeByMetadataName("EgoMDM.Core.PoseDecoder");
            foreach (var m in decoder.GetMembers("Decode").OfType<IMethodSymbol>()) walker.Walk(m);
            return _real = new CSharpCompilationAndWalker { Compilation = compilation, Walker = walker, Jobs = jobs, Time = watch.Elapsed };
        }

        [Test]
        public void RuntimeCompilesForTheWalk()
        {
            var errors = Real().Compilation.GetDiagnostics().Where(d => d.Severity == DiagnosticSeverity.Error).Take(20).ToList();
            Assert.That(errors, Is.Empty, string.Join("\n", errors));
        }

        [Test]
        public void EverythingBurstCompilesIsBurstCompatible()
        {
            var r = Real();
            TestContext.WriteLine("entry points: " + string.Join(", ", r.Walker.Roots));
            TestContext.WriteLine(r.Walker.Walked.Count + " methods walked in " + r.Time.TotalMilliseconds.ToString("F0") + " ms: " + string.Join(", ", r.Walker.Walked));
            // The decode path really was walked, down to the IK and the math.
            Assert.That(r.Walker.Walked, Has.Some.StartsWith("LimbIK.Solve("));
            Assert.That(r.Walker.Walked, Has.Some.StartsWith("ForwardKinematics.Compute("));
            Assert.That(r.Walker.Walked, Has.Some.StartsWith("Rotation.FromRot6D("));
            Assert.That(r.Walker.Violations.Select(v => v.ToString()), Is.Empty, string.Join("\n", r.Walker.Violations));
        }

        [Test]
        public void NoBurstCompileUsesFastFloatMode()
        {
            var fast = Real().Walker.FastFloatModes();
            Assert.That(fast, Is.Empty, string.Join("\n", fast));
        }

        // Synthetic sources: the walker on each kind of violation.

        const string Prelude = @"
using System;
namespace Unity.Burst
{
    public enum FloatMode { Default = 0, Strict = 1, Deterministic = 2, Fast = 3 }
    public enum FloatPrecision { Standard = 0, High = 1, Medium = 2, Low = 3 }
    [AttributeUsage(AttributeTargets.Class | AttributeTargets.Struct | AttributeTargets.Method)]
    public class BurstCompileAttribute : Attribute
    {
        public BurstCompileAttribute() { }
        public BurstCompileAttribute(FloatPrecision p, FloatMode m) { }
        public FloatMode FloatMode { get; set; }
    }
    [AttributeUsage(AttributeTargets.Method)] public class BurstDiscardAttribute : Attribute { }
}
namespace Unity.Jobs { public interface IJob { void Execute(); } public interface IJobParallelFor { void Execute(int index); } }
namespace UnityEngine.Animations { public struct AnimationStream { } public interface IAnimationJob { void ProcessAnimation(AnimationStream s); void ProcessRootMotion(AnimationStream s); } }
";

        static BurstWalker WalkSynthetic(string code)
        {
            var c = BurstWalker.Compile(new[] { ("Prelude.cs", Prelude), ("Synthetic.cs", code) }, Array.Empty<string>());
            var errors = c.GetDiagnostics().Where(d => d.Severity == DiagnosticSeverity.Error).ToList();
            Assert.That(errors, Is.Empty, "the synthetic source must compile: " + string.Join("\n", errors));
            var w = new BurstWalker(c);
            foreach (var root in w.JobEntryPoints()) w.Walk(root);
            return w;
        }

        const string Synthetic = @"
using System;
using System.Collections.Generic;
using Unity.Burst;
using Unity.Jobs;
using UnityEngine.Animations;

public struct V { public float x; public V(float x) { this.x = x; } public static V operator +(V a, V b) => Helpers.Add(a, b); }
public interface IShape { float Area(); }
public struct Square : IShape { public float Side; public float Area() => Side * Side; }
public class Box { public float Size; }

public static class Helpers
{
    static readonly int[] Table = { 1, 2, 3 };
    static int s_counter;
    public static V Add(V a, V b) { s_counter++; return new V(a.x + b.x); }           // static mutable field, via operator +
    public static int Lookup(int i) => Table[i];                                      // fine: direct indexing
    public static int Sum(int[] values) => values.Length;                             // managed array parameter
    public static int PassTable() => Sum(Table);                                      // a static readonly array passed around
    public static float Boxed(Square s) { IShape shape = s; return shape.Area(); }    // boxing and a managed local
    public static int Params(params int[] xs) => 0;
    public static void Throws(float x) { if (x < 0f) throw new ArgumentException(""negative""); }
    public static float Catches(float x) { try { return x; } catch (Exception) { return 0f; } }
    public static float Finally(float x) { try { return x; } finally { s_counter = 0; } }
    public static int Loops(List<int> list) { int n = 0; foreach (int i in list) n += i; return n; }
    public static string Interpolates(float x) => $""{x}"";
    public static int Reflects() => typeof(V).Name.Length;
    public static float Allocates() => new Box().Size;
    public static int Delegates() { Func<int> f = () => 1; return f(); }
    public static float CallsDotNet(float x) => (float)Convert.ToDouble(x);
    public static float Fine(float x) => MathF.Sqrt(Math.Abs(x)) + (float.IsFinite(x) ? 1f : 0f) + Lookup(0);
    public static int Property => s_counter;                                         // static mutable, via a getter
    public static float Generic<T>(T shape) where T : struct, IShape => shape.Area();   // constrained call: no boxing
    [BurstDiscard] public static void Log(float x) { throw new InvalidOperationException(x.ToString()); } // left out by Burst
}

[BurstCompile] public struct OperatorJob : IJob { public void Execute() { var v = new V(1f) + new V(2f); } }
[BurstCompile] public struct ArrayJob : IJob { public void Execute() { Helpers.PassTable(); } }
[BurstCompile] public struct BoxingJob : IJob { public void Execute() { Helpers.Boxed(new Square()); } }
[BurstCompile] public struct ParamsJob : IJob { public void Execute() { Helpers.Params(1, 2, 3); } }
[BurstCompile] public struct ThrowJob : IJobParallelFor { public void Execute(int i) { Helpers.Throws(i); } }
[BurstCompile] public struct CatchJob : IJob { public void Execute() { Helpers.Catches(1f); } }
[BurstCompile] public struct FinallyJob : IJob { public void Execute() { Helpers.Finally(1f); } }
[BurstCompile] public struct ForeachJob : IJob { public void Execute() { Helpers.Loops(null); } }
[BurstCompile] public struct InterpolationJob : IJob { public void Execute() { Helpers.Interpolates(1f); } }
[BurstCompile] public struct TypeofJob : IJob { public void Execute() { Helpers.Reflects(); } }
[BurstCompile] public struct NewClassJob : IJob { public void Execute() { Helpers.Allocates(); } }
[BurstCompile] public struct DelegateJob : IJob { public void Execute() { Helpers.Delegates(); } }
[BurstCompile] public struct DotNetJob : IJob { public void Execute() { Helpers.CallsDotNet(1f); } }
[BurstCompile] public struct PropertyJob : IJob { public void Execute() { int n = Helpers.Property; } }
[BurstCompile] public struct AnimationJob : IAnimationJob
{
    public void ProcessAnimation(AnimationStream s) { Helpers.Fine(1f); Helpers.Log(1f); Helpers.Generic(new Square { Side = 2f }); }
    public void ProcessRootMotion(AnimationStream s) { }
}
[BurstCompile] public struct ManagedFieldJob : IJob { public float[] Weights; public void Execute() { } }
[BurstCompile] public struct ManagedReturnJob : IJob { public void Execute() { var n = Environment.NewLine; } }
public struct NotBurstJob : IJob { public void Execute() { throw new Exception(); } }  // no [BurstCompile]: not walked
";

        static List<BurstWalker.Violation> From(BurstWalker w, string job) =>
            w.Violations.Where(v => v.Chain[0].StartsWith(job + ".", StringComparison.Ordinal)).ToList();

        static void Expect(BurstWalker w, string job, string rule, string detail, params string[] chain)
        {
            var found = From(w, job);
            var hit = found.Where(v => v.Rule == rule && v.Detail.Contains(detail)).ToList();
            Assert.That(hit, Is.Not.Empty, job + ": expected " + rule + " (" + detail + "), found:\n" + string.Join("\n", found));
            for (int i = 0; i < chain.Length; i++)
                Assert.That(hit[0].Chain[i], Does.StartWith(chain[i]), job + " chain: " + string.Join(" -> ", hit[0].Chain));
        }

        [Test]
        public void EachKindOfViolationIsReportedWithItsCallChain()
        {
            var w = WalkSynthetic(Synthetic);
            TestContext.WriteLine(string.Join("\n", w.Violations));
            Expect(w, "OperatorJob", "static mutable field", "Helpers.s_counter", "OperatorJob.Execute", "V.op_Addition", "Helpers.Add");
            Expect(w, "ArrayJob", "managed array", "Helpers.Table used other than by direct indexing", "ArrayJob.Execute", "Helpers.PassTable");
            Expect(w, "ArrayJob", "managed type", "parameter values of type int[]", "ArrayJob.Execute", "Helpers.PassTable", "Helpers.Sum");
            Expect(w, "BoxingJob", "boxing", "Square to IShape", "BoxingJob.Execute", "Helpers.Boxed");
            Expect(w, "BoxingJob", "managed type", "local shape of type IShape");
            Expect(w, "ParamsJob", "params array", "Params");
            Expect(w, "ThrowJob", "exception", "throw", "ThrowJob.Execute", "Helpers.Throws");
            Expect(w, "ThrowJob", "managed allocation", "new System.ArgumentException");
            Expect(w, "CatchJob", "exception", "try/catch");
            Expect(w, "FinallyJob", "exception", "try/finally");
            Expect(w, "ForeachJob", "managed collection", "foreach over System.Collections.Generic.List<int>");
            Expect(w, "InterpolationJob", "managed allocation", "string interpolation");
            Expect(w, "InterpolationJob", "managed type", "returns string");
            Expect(w, "TypeofJob", "reflection", "typeof(V)");
            Expect(w, "NewClassJob", "managed allocation", "new Box");
            Expect(w, "DelegateJob", "managed type", "delegate or lambda");
            Expect(w, "DotNetJob", "non-Burst API", "System.Convert.ToDouble");
            Expect(w, "PropertyJob", "static mutable field", "Helpers.s_counter", "PropertyJob.Execute", "Helpers.Property.get");
            Expect(w, "ManagedFieldJob", "managed type", "job field ManagedFieldJob.Weights of type float[]");
            Expect(w, "ManagedReturnJob", "managed type", "get_NewLine returns string");
            // Fine code, a [BurstDiscard] method and a job without [BurstCompile] report nothing.
            Assert.That(From(w, "AnimationJob"), Is.Empty, string.Join("\n", From(w, "AnimationJob")));
            Assert.That(From(w, "NotBurstJob"), Is.Empty);
            Assert.That(w.Roots, Does.Contain("AnimationJob.ProcessRootMotion(AnimationStream)"));
            Assert.That(w.Walked, Has.Some.StartsWith("Helpers.Lookup("));
        }

        [Test]
        public void FastFloatModeIsReported()
        {
            var c = BurstWalker.Compile(new[] { ("Prelude.cs", Prelude), ("Fast.cs", @"
using Unity.Burst;
[BurstCompile(FloatPrecision.Standard, FloatMode.Fast)] public struct A : Unity.Jobs.IJob { public void Execute() { } }
[BurstCompile(FloatMode = FloatMode.Fast)] public struct B : Unity.Jobs.IJob { public void Execute() { } }
[BurstCompile(FloatPrecision.Standard, FloatMode.Strict)] public struct C : Unity.Jobs.IJob { public void Execute() { } }
[BurstCompile] public struct D : Unity.Jobs.IJob { public void Execute() { } }
") }, Array.Empty<string>());
            var fast = new BurstWalker(c).FastFloatModes();
            Assert.That(fast.Count, Is.EqualTo(2), string.Join("\n", fast));
            Assert.That(fast[0], Does.Contain("Fast.cs:3"));
            Assert.That(fast[1], Does.Contain("Fast.cs:4"));
        }
    }
}
