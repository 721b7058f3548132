using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Reflection;
using NUnit.Framework;

namespace EgoMDM.Package.Tests
{
    public class UnityStubFidelityTests
    {
        static Assembly Stubs => typeof(UnityEngine.Vector3).Assembly;

        static PackageApiList PackageList => PackageApiList.Parse(File.ReadAllLines(PackageApiList.DefaultPath));

        [Test]
        public void EveryStubbedTypeAndMemberExistsInUnityWithTheSameKind()
        {
            var surface = UnityApiSurface.Of(Stubs.GetTypes()).ToList();
            Assert.That(surface.Count, Is.GreaterThan(30), "the stubs should have been found");
            var problems = UnityStubFidelity.Problems(surface, UnityApiDatabase.Shared, PackageList);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [Test]
        public void PackageApiListIsWellFormedAndEveryLineIsStubbed()
        {
            var list = PackageList;
            Assert.That(list.Errors, Is.Empty, string.Join("\n", list.Errors));
            Assert.That(list.Entries.Count, Is.GreaterThan(0));
            var stubbed = new HashSet<string>(UnityApiSurface.Of(Stubs.GetTypes()).Select(UnityApiName.OfMember));
            foreach (var e in list.Entries)
                Assert.That(stubbed.Contains(e.Fqn), Is.True, "package-api.txt line " + e.Line + " is not stubbed: " + e.Fqn);
        }

        [Test]
        public void DatabaseLoadsUnity6Api()
        {
            Assert.That(UnityApiDatabase.Shared.Count, Is.GreaterThan(40000));
        }

        // The name format must be the database's, or the comparison above proves nothing.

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

        // The check must be able to fail.

        [Test]
        public void AWrongMemberNameIsNotFound()
        {
            var db = UnityApiDatabase.Shared;
            Assert.That(db.TryGetKind(
                "UnityEngine.XR.InputDevice.TryGetFeatureValue(UnityEngine.XR.InputFeatureUsage`1<System.Boolean>,System.Boolean&)", out _), Is.True);
            Assert.That(db.TryGetKind(
                "UnityEngine.XR.InputDevice.TryGetFeatureValues(UnityEngine.XR.InputFeatureUsage`1<System.Boolean>,System.Boolean&)", out _), Is.False);
            Assert.That(db.TryGetKind("UnityEngine.XR.InputDevice.TryGetFeatureValue(UnityEngine.XR.InputFeatureUsage`1<System.Double>,System.Double&)", out _),
                Is.False, "Unity has no double overload");
        }

        [Test]
        public void AFieldStubbedAsAPropertyIsReported()
        {
            var problems = UnityStubFidelity.Compare("UnityEngine.Vector3.x", "property",
                UnityApiDatabase.Shared.TryGetKind("UnityEngine.Vector3.x", out string k) ? k : null, "unity6-api.db").ToList();
            Assert.That(problems.Count, Is.EqualTo(1));
            StringAssert.StartsWith("kind differs", problems[0]);
        }

        [Test]
        public void InventedStubTypesAndMembersAreReported()
        {
            var surface = UnityApiSurface.Of(new[] { typeof(UnityEngine.XR.FakeHeadset), typeof(Unity.Mathematics.fakefloat5) }).ToList();
            var problems = UnityStubFidelity.Problems(surface, UnityApiDatabase.Shared, PackageList);
            Assert.That(problems, Has.Some.StartsWith("not in unity6-api.db: UnityEngine.XR.FakeHeadset (type)"));
            Assert.That(problems, Has.Some.StartsWith("not in unity6-api.db: UnityEngine.XR.FakeHeadset.Recenter(System.Single)"));
            Assert.That(problems, Has.Some.StartsWith("not in package-api.txt: Unity.Mathematics.fakefloat5 (type)"));
            Assert.That(problems.Count, Is.EqualTo(5), string.Join("\n", problems));
        }

        [Test]
        public void PackageApiLinesWithoutADocumentationPageAreRejected()
        {
            var list = PackageApiList.Parse(new[]
            {
                "# comment",
                "Unity.Mathematics.float3 | type | https://docs.unity3d.com/Packages/com.unity.mathematics@1.3/api/Unity.Mathematics.float3.html",
                "Unity.Mathematics.float3.x | field | https://example.com/float3",
                "Unity.Mathematics.float3.y | field",
                "Unity.Mathematics.float3.z | member | https://docs.unity3d.com/x",
            });
            Assert.That(list.Errors.Count, Is.EqualTo(3), string.Join("\n", list.Errors));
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

namespace Unity.Mathematics
{
    public struct fakefloat5
    {
        public float v;
    }
}
