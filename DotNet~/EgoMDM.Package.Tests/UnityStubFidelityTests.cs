using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Linq;
using System.Reflection;
using NUnit.Framework;

namespace EgoMDM.Package.Tests
{
    public class UnityStubFidelityTests
    {
        /// <summary>Every stub assembly (DotNet~/UnityStubs/&lt;Name&gt;), loaded from this test's references.</summary>
        public static List<Assembly> StubAssemblies()
        {
            var list = new List<Assembly>();
            foreach (string name in UnityAssemblies.Package.Keys)
                list.Add(Assembly.Load(new AssemblyName(name)));
            return list;
        }

        const string MutantPrefix = "EgoMDM.Package.Tests.Mutants.";

        static List<string> MutantProblems(Type t) =>
            StubFidelity.Problems(new[] { t }, PackageApiIndex.Shared, UnityApiDatabase.Shared, MutantPrefix);

        [Test]
        public void EveryStubTypeAndMemberExistsInUnityWithTheSameSignature()
        {
            var types = StubAssemblies().SelectMany(a => a.GetTypes()).ToList();
            Assert.That(types.Count, Is.GreaterThan(15), "the stubs should have been found");
            var watch = Stopwatch.StartNew();
            var problems = StubFidelity.Problems(types, PackageApiIndex.Shared, UnityApiDatabase.Shared);
            TestContext.WriteLine("compared " + types.Count + " stub types in " + watch.ElapsedMilliseconds + " ms");
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void EveryStubProjectIsAUnityAssemblyOfThePackageItNames()
        {
            // UnityAssemblies maps stub assembly -> package; the package's own asmdefs must declare that name.
            foreach (var kv in UnityAssemblies.Package)
            {
                if (kv.Value == null) continue;
                Assert.That(UnityPackageMirror.Packages.TryGetValue(kv.Value, out var p), Is.True, kv.Value + " is not mirrored");
                var names = System.IO.Directory.GetFiles(p.Folder, "*.asmdef", System.IO.SearchOption.AllDirectories)
                    .Select(f => AssemblyDefinition.Load(f, p.Folder).Name);
                Assert.That(names, Does.Contain(kv.Key), kv.Value + " declares no assembly " + kv.Key);
            }
            foreach (string dir in System.IO.Directory.GetDirectories(System.IO.Path.Combine(PackageRoot.Path, "DotNet~", "UnityStubs")))
                Assert.That(UnityAssemblies.Package.ContainsKey(System.IO.Path.GetFileName(dir)), Is.True,
                    "DotNet~/UnityStubs/" + System.IO.Path.GetFileName(dir) + " is not a known Unity assembly (UnityAssemblies)");
        }

        [Test]
        public void TheseTestsSeeEveryStubAssembly()
        {
            string project = System.IO.File.ReadAllText(System.IO.Path.Combine(PackageRoot.Path, "DotNet~", "EgoMDM.Package.Tests", "EgoMDM.Package.Tests.csproj"));
            foreach (string name in UnityAssemblies.Package.Keys)
                StringAssert.Contains("<ProjectReference Include=\"../" + UnityAssemblies.StubProject(name) + "\" />", project,
                    "EgoMDM.Package.Tests must reference the stub project " + name + " to reflect over it");
        }

        [Test]
        public void EachStubProjectReferencesOnlyWhatItsRealAssemblyReferences()
        {
            // A stub referencing more than the real assembly could let a stub signature use a type the real one cannot.
            string stubs = System.IO.Path.Combine(PackageRoot.Path, "DotNet~", "UnityStubs");
            var checkedAny = false;
            foreach (var kv in UnityAssemblies.Package)
            {
                var project = System.Xml.Linq.XDocument.Load(System.IO.Path.Combine(PackageRoot.Path, "DotNet~", UnityAssemblies.StubProject(kv.Key)));
                var refs = project.Descendants("ProjectReference").Select(e => System.IO.Path.GetFileNameWithoutExtension(e.Attribute("Include").Value)).ToList();
                if (kv.Value == null)
                {
                    Assert.That(refs, Is.SubsetOf(kv.Key == "UnityEditor" ? new[] { "UnityEngine" } : new string[0]), kv.Key);
                    continue;
                }
                var p = UnityPackageMirror.Packages[kv.Value];
                var real = System.IO.Directory.GetFiles(p.Folder, "*.asmdef", System.IO.SearchOption.AllDirectories)
                    .Select(f => AssemblyDefinition.Load(f, p.Folder)).First(a => a.Name == kv.Key);
                if (real.References.Any(r => r.StartsWith("GUID:", StringComparison.Ordinal))) continue; // unresolvable without .meta files (OpenXR)
                var allowed = new HashSet<string>(real.References) { "UnityEngine" };
                if (real.IsEditorOnly) allowed.Add("UnityEditor");
                Assert.That(refs, Is.SubsetOf(allowed), kv.Key + " references more than " + kv.Value + "'s asmdef does");
                checkedAny = true;
            }
            Assert.That(checkedAny, Is.True);
        }

        [Test]
        public void TheIndexReadsThePackagesSources()
        {
            var index = PackageApiIndex.Shared;
            TestContext.WriteLine(index.Files + " files, " + index.Types.Count + " types, " + index.Unresolved +
                                  " unresolved type names, built in " + index.BuildTime.TotalMilliseconds.ToString("F0") + " ms (parse " +
                                  index.ParseTime.TotalMilliseconds.ToString("F0") + " ms, known names " + index.NamesTime.TotalMilliseconds.ToString("F0") + " ms)");
            TestContext.WriteLine("most frequent unresolved: " + string.Join(", ", index.UnresolvedNames.OrderByDescending(kv => kv.Value).Take(40).Select(kv => kv.Key + " " + kv.Value)));
            Assert.That(index.Files, Is.GreaterThan(500));
            // Spot checks with known signatures, one per kind of construct the resolver handles.
            var math = index.Types["Unity.Mathematics.math"];
            Assert.That(math.Static, Is.True);
            Assert.That(math.Assembly, Is.EqualTo("Unity.Mathematics"));
            Assert.That(math.Members["sincos"].Select(m => m.ToString()), Does.Contain(
                "static method Unity.Mathematics.math.sincos(System.Single, out System.Single, out System.Single) : System.Void"));
            Assert.That(index.Types["Unity.Mathematics.quaternion"].Members["identity"].Single().ToString(),
                Is.EqualTo("static field Unity.Mathematics.quaternion.identity : Unity.Mathematics.quaternion [readonly]"));
            Assert.That(index.Types["Unity.Mathematics.float3"].Members["op_Addition"].Select(m => m.Key),
                Does.Contain("op_Addition(Unity.Mathematics.float3,Unity.Mathematics.float3)"));
            Assert.That(index.Types["Unity.Mathematics.float3"].Members["op_Implicit"].Select(m => m.Key),
                Does.Contain("op_Implicit(UnityEngine.Vector3)~Unity.Mathematics.float3"), "using UnityEngine resolved against the database");
            var tensor = index.Types["Unity.Sentis.Tensor`1"];
            Assert.That(tensor.Kind, Is.EqualTo("class"));
            Assert.That(tensor.Package, Is.EqualTo("com.unity.sentis"));
            Assert.That(index.Types["UnityEngine.InputSystem.InputTestFixture"].Assembly, Is.EqualTo("Unity.InputSystem.TestFramework"));
            Assert.That(index.Types["UnityEngine.TestTools.UnityTestAttribute"].Assembly, Is.EqualTo("UnityEngine.TestRunner"));
            Assert.That(index.Types["Unity.XR.CoreUtils.XROrigin"].Package, Is.EqualTo("com.unity.xr.core-utils"));
            Assert.That(index.Types.ContainsKey("Unity.InferenceEngine.Tensor`1"), Is.True);
            var add = index.Types["UnityEngine.InputSystem.InputSystem"].Members["AddDevice"];
            Assert.That(add.Select(m => m.Key), Does.Contain("AddDevice``1(System.String)"), "generic method, optional parameter");
            Assert.That(add.Single(m => m.Arity == 1).Returns, Is.EqualTo("!!0"));
            Assert.That(index.NamespacePackages["UnityEngine.XR.OpenXR"], Does.Contain("com.unity.xr.openxr"));
            Assert.That(index.BuildTime.TotalSeconds, Is.LessThan(30), "the index must stay cheap");
        }

        [TestCase("Unity.Sentis", "com.unity.sentis")]
        [TestCase("Unity.InferenceEngine", "com.unity.ai.inference")]
        [TestCase("UnityEngine.InputSystem", "com.unity.inputsystem")]
        [TestCase("UnityEngine.InputSystem.XR", "com.unity.inputsystem")]
        [TestCase("UnityEngine.XR.OpenXR", "com.unity.xr.openxr")]
        [TestCase("Unity.XR.CoreUtils", "com.unity.xr.core-utils")]
        [TestCase("Unity.Collections", "com.unity.collections")]
        [TestCase("Unity.Mathematics", "com.unity.mathematics")]
        [TestCase("Unity.Burst", "com.unity.burst")]
        [TestCase("UnityEngine.TestTools", "com.unity.test-framework")]
        public void NamespacesBelongToTheirPackages(string ns, string package)
        {
            Assert.That(PackageApiIndex.Shared.NamespacePackages[ns], Is.EqualTo(new[] { package }));
        }

        [Test]
        public void EngineTypesOfSharedNamespacesAreAnsweredByTheDatabase()
        {
            // NativeArray is UnityEngine.CoreModule's, not com.unity.collections': the index lacks it, the database has it.
            Assert.That(PackageApiIndex.Shared.Types.ContainsKey("Unity.Collections.NativeArray`1"), Is.False);
            Assert.That(UnityApiDatabase.Shared.TryGetKind("Unity.Collections.NativeArray`1", out string k) && k == "type", Is.True);
            Assert.That(StubFidelity.SharedWithEngine, Does.Contain("Unity.Collections"));
            // IJob has no type row, only its Execute: documented by its members.
            Assert.That(UnityApiDatabase.Shared.HasType("Unity.Jobs.IJob"), Is.True);
            Assert.That(UnityApiDatabase.Shared.HasType("Unity.Collections.NativeArray`1"), Is.True);
            Assert.That(UnityApiDatabase.Shared.HasType("Unity.Jobs.IJobFake"), Is.False);
            var ijob = StubFidelity.Problems(new[] { typeof(Mutants.Unity.Jobs.IJob) }, PackageApiIndex.Shared, UnityApiDatabase.Shared, MutantPrefix);
            Assert.That(ijob, Is.Empty, string.Join("\n", ijob));
            // A package-only namespace is not: the database's Input System pages are not what the package declares.
            Assert.That(StubFidelity.SharedWithEngine, Does.Not.Contain("UnityEngine.InputSystem"));
        }

        [Test]
        public void DatabaseLoadsUnity6Api()
        {
            Assert.That(UnityApiDatabase.Shared.Count, Is.GreaterThan(40000));
        }

        // The name format must be the database's, or the engine comparison proves nothing.

        [Test]
        public void NamesFollowTheDatabaseFormat()
        {
            var device = typeof(UnityEngine.XR.InputDevice);
            var boolOverload = device.GetMethod("TryGetFeatureValue",
                new[] { typeof(UnityEngine.XR.InputFeatureUsage<bool>), typeof(bool).MakeByRefType() });
            Assert.That(UnityApiName.OfMember(boolOverload), Is.EqualTo(
                "UnityEngine.XR.InputDevice.TryGetFeatureValue(UnityEngine.XR.InputFeatureUsage`1<System.Boolean>,System.Boolean&)"));
            Assert.That(UnityApiName.OfMember(typeof(UnityEngine.Vector3).GetConstructors()[0]),
                Is.EqualTo("UnityEngine.Vector3.#ctor(System.Single,System.Single,System.Single)"));
            Assert.That(UnityApiName.OfMember(typeof(Unity.Collections.LowLevel.Unsafe.UnsafeUtility).GetMethod("As")),
                Is.EqualTo("Unity.Collections.LowLevel.Unsafe.UnsafeUtility.As(U&)"));
            Assert.That(UnityApiName.OfType(typeof(UnityEngine.XR.InputFeatureUsage<>)),
                Is.EqualTo("UnityEngine.XR.InputFeatureUsage`1"));
            Assert.That(UnityApiName.OfMember(typeof(UnityEngine.Time).GetProperty("unscaledTimeAsDouble")),
                Is.EqualTo("UnityEngine.Time.unscaledTimeAsDouble"));
            Assert.That(UnityApiName.OfMember(typeof(List<int>).GetMethod("Clear")), Is.EqualTo("System.Collections.Generic.List_1.Clear"));
        }

        [Test]
        public void ReflectedSignaturesUseTheCanonicalForm()
        {
            var api = ReflectedApi.Of(typeof(Mutants.Unity.Mathematics.math));
            var m = api.Members["sincos"].Single();
            Assert.That(m.Parameters.Select(p => p.Modifier), Is.EqualTo(new[] { "", "ref", "out" }));
            Assert.That(m.Static, Is.True);
            var list = ReflectedApi.Of(typeof(List<>));
            Assert.That(list.Members["Add"].Single().Parameters[0].Type, Is.EqualTo("!0"));
            Assert.That(list.Members["ConvertAll"].Single().Returns, Is.EqualTo("System.Collections.Generic.List`1<!!0>"));
            Assert.That(list.Members["Item"].Single().Accessors, Is.EqualTo("get;set"));
        }

        // The check must be able to fail: engine side (database) ...

        [Test]
        public void AWrongEngineMemberNameIsNotFound()
        {
            var db = UnityApiDatabase.Shared;
            Assert.That(db.TryGetKind(
                "UnityEngine.XR.InputDevice.TryGetFeatureValue(UnityEngine.XR.InputFeatureUsage`1<System.Boolean>,System.Boolean&)", out _), Is.True);
            Assert.That(db.TryGetKind("UnityEngine.XR.InputDevice.TryGetFeatureValue(UnityEngine.XR.InputFeatureUsage`1<System.Double>,System.Double&)", out _),
                Is.False, "Unity has no double overload");
        }

        [Test]
        public void InventedEngineTypesAndMembersAreReported()
        {
            var problems = StubFidelity.Problems(new[] { typeof(UnityEngine.XR.FakeHeadset) }, PackageApiIndex.Shared, UnityApiDatabase.Shared);
            Assert.That(problems, Has.Some.StartsWith("not in unity6-api.db: UnityEngine.XR.FakeHeadset (type)"));
            Assert.That(problems, Has.Some.StartsWith("not in unity6-api.db: UnityEngine.XR.FakeHeadset.Recenter(System.Single)"));
            Assert.That(problems, Has.Some.StartsWith("not in unity6-api.db: UnityEngine.XR.FakeHeadset.fakeField"));
            Assert.That(problems.Count, Is.EqualTo(3), string.Join("\n", problems));
            problems = MutantProblems(typeof(Mutants.UnityEngine.Vector3));
            Assert.That(problems, Is.EqualTo(new[] { "kind differs: UnityEngine.Vector3.x is a property in the stubs but a field in unity6-api.db" }));
        }

        // ... and package side (sources): one mutant per property of a signature.

        [Test]
        public void EachWrongPartOfAPackageSignatureIsReported()
        {
            var problems = MutantProblems(typeof(Mutants.Unity.Mathematics.math));
            TestContext.WriteLine(string.Join("\n", problems));
            Assert.That(problems, Has.Some.StartsWith("no such overload: static method Unity.Mathematics.math.dot(Unity.Mathematics.float3, Unity.Mathematics.float4)"),
                "wrong parameter type");
            Assert.That(problems, Has.Some.Matches("signature differs: .*math.sincos.* parameter 2 is 'ref' in the stub but 'out' in the package"),
                "wrong modifier");
            Assert.That(problems, Has.Some.Matches("signature differs: .*math.length.* returns System.Int32 in the stub but System.Single in the package"),
                "wrong return type");
            Assert.That(problems, Has.Some.Matches("signature differs: .*math.cross.* parameter 2 is optional in the stub but required"),
                "optional where required");
            Assert.That(problems, Has.Some.StartsWith("missing member: static method Unity.Mathematics.math.fakeclamp01"), "missing member");
            Assert.That(problems.Count, Is.EqualTo(5), string.Join("\n", problems));

            problems = MutantProblems(typeof(Mutants.Unity.Mathematics.quaternion));
            Assert.That(problems, Has.Some.Matches("signature differs: method Unity.Mathematics.quaternion.AxisAngle.*is an instance member in the stub but static"),
                "instance where static");
            Assert.That(problems, Has.Some.Matches("quaternion.identity .*is '' in the stub but 'readonly'"), "writable where readonly");
            Assert.That(problems, Has.Some.Matches("signature differs: .*quaternion.value .*has type Unity.Mathematics.float3 in the stub but Unity.Mathematics.float4"),
                "wrong field type");
            Assert.That(problems.Count, Is.EqualTo(3), string.Join("\n", problems));

            problems = MutantProblems(typeof(Mutants.UnityEngine.InputSystem.InputSystem));
            Assert.That(problems, Has.Some.StartsWith("no such overload: static method UnityEngine.InputSystem.InputSystem.AddDevice(System.String = ...)"),
                "wrong generic arity");
            Assert.That(problems, Has.Some.Contains("AddDevice<1>(System.String = ...) : !!0"), "the real overloads are listed");
            Assert.That(problems, Has.Some.Matches("signature differs: .*InputSystem.version .*has a set accessor the package's lacks"), "accessor");
            Assert.That(problems.Count, Is.EqualTo(2), string.Join("\n", problems));

            problems = MutantProblems(typeof(Mutants.Unity.Mathematics.float3x3));
            Assert.That(problems[0], Is.EqualTo("kind differs: Unity.Mathematics.float3x3 is a class in the stubs but a struct in com.unity.mathematics (Unity.Mathematics)"),
                "wrong type kind");
            // A class's implicit public constructor allows `new float3x3()` here; Mathematics declares none without parameters.
            Assert.That(problems[1], Does.StartWith("no such overload: constructor Unity.Mathematics.float3x3..ctor()"));
            Assert.That(problems.Count, Is.EqualTo(2), string.Join("\n", problems));

            problems = MutantProblems(typeof(Mutants.Unity.Mathematics.float7));
            Assert.That(problems, Is.EqualTo(new[] { "not in the sources of com.unity.mathematics: struct Unity.Mathematics.float7" }), "invented type");
        }

        [Test]
        public void AStubInTheWrongAssemblyIsReported()
        {
            // As if float3 were stubbed in UnityEngine: code referencing only UnityEngine would compile here but not in Unity.
            var problems = StubFidelity.Problems(new[] { typeof(Unity.Mathematics.float3) }, PackageApiIndex.Shared, UnityApiDatabase.Shared,
                assemblyOverride: "UnityEngine");
            Assert.That(problems, Is.EqualTo(new[] { "wrong assembly: Unity.Mathematics.float3 is stubbed in UnityEngine but declared by com.unity.mathematics (Unity.Mathematics)" }));
            problems = StubFidelity.Problems(new[] { typeof(UnityEngine.Vector3) }, PackageApiIndex.Shared, UnityApiDatabase.Shared,
                assemblyOverride: "Unity.Mathematics");
            Assert.That(problems, Is.EqualTo(new[] { "wrong assembly: UnityEngine.Vector3 is an engine type (UnityEngine) but stubbed in Unity.Mathematics" }));
            Assert.That(StubFidelity.Problems(new[] { typeof(Unity.Mathematics.float3), typeof(UnityEngine.Vector3) }, PackageApiIndex.Shared,
                UnityApiDatabase.Shared), Is.Empty, "both are where they belong");
        }
    }
}

// Deliberately invented API, for the negative tests above (the names do not exist in Unity).
namespace UnityEngine.XR
{
    public sealed class FakeHeadset
    {
        public int fakeField;
        public void Recenter(float seconds) { }
    }
}

// Mutants: real Unity types, each with members that are wrong in exactly one way. Their namespace loses the
// "EgoMDM.Package.Tests.Mutants." prefix before the comparison, so they stand for the real types.
namespace EgoMDM.Package.Tests.Mutants.UnityEngine
{
    public struct Vector3
    {
        public float x { get; set; } // a field in Unity
    }
}

#pragma warning disable CS8981 // lower-case type names: they are Mathematics' own
namespace EgoMDM.Package.Tests.Mutants.Unity.Mathematics
{
    using global::Unity.Mathematics;

    public static class math
    {
        public static float dot(float3 x, float4 y) => 0f;                       // parameter type (float3, float3)
        public static void sincos(float x, ref float s, out float c) { c = 0f; } // modifier (out)
        public static int length(float3 x) => 0;                                 // return type (float)
        public static float3 cross(float3 x, float3 y = default) => x;           // optional (required)
        public static float fakeclamp01(float x) => x;                           // missing
        public static float3 normalize(float3 x) => x;                           // correct: must not be reported
    }

    public struct quaternion
    {
        public static quaternion identity;  // static readonly in Mathematics: instance and writable here
        public float3 value;                // float4 in Mathematics
        public quaternion(float4 value) { identity = default; this.value = default; } // correct
        public quaternion AxisAngle(float3 axis, float angle) => default; // static in Mathematics
    }

    public class float3x3 { } // a struct in Mathematics

    public struct float7 { }  // invented
}

namespace EgoMDM.Package.Tests.Mutants.Unity.Jobs
{
    public interface IJob { void Execute(); } // correct: the database has Unity.Jobs.IJob.Execute but no type row
}

namespace EgoMDM.Package.Tests.Mutants.UnityEngine.InputSystem
{
    public static class InputSystem
    {
        public static object AddDevice(string name = null) => null; // generic arity: AddDevice<TDevice>(string name = null)
        public static float pollingFrequency { get; set; }           // correct
        public static System.Version version { get; set; }          // get-only in the Input System
    }
}
