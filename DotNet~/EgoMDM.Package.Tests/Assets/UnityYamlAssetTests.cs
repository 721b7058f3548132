using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using NUnit.Framework;

namespace EgoMDM.Package.Tests
{
    /// <summary>Every prefab, scene and asset of the package references scripts, fields and objects that exist;
    /// the checker itself is tested on hand-written YAML, good and each kind of bad, so it cannot pass vacuously
    /// while the package has no YAML assets.</summary>
    public class UnityYamlAssetTests
    {
        [Test]
        public void EveryYamlAssetOfThePackageResolves()
        {
            string root = PackageRoot.Path;
            var files = UnityAssetListing.CandidateFiles(root);
            var checker = UnityYamlChecker.ForPackage(root, files);
            Assert.That(checker.Scripts.Count, Is.GreaterThan(0), "the package's scripts (.cs with .meta) were found");
            var assets = files.Where(f => UnityAssetListing.IsUnityVisible(f) && UnityYamlChecker.IsYamlAsset(f)).ToList();
            var problems = new List<string>();
            foreach (string rel in assets) problems.AddRange(checker.Check(rel, File.ReadAllText(Path.Combine(root, rel))));
            TestContext.WriteLine(assets.Count + " YAML assets checked: " + string.Join(", ", assets));
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        // The checker on hand-written YAML.

        const string BaseGuid = "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";
        const string RigGuid = "bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb";
        const string MaterialGuid = "cccccccccccccccccccccccccccccccc";
        const string OrphanGuid = "dddddddddddddddddddddddddddddddd";

        static UnityYamlChecker Synthetic() => new UnityYamlChecker(new[]
        {
            ("Runtime/RigBase.cs", @"
using System; using UnityEngine;
public abstract class RigBase : MonoBehaviour
{
    [SerializeField] protected float m_Weight;
    public int count;
    [NonSerialized] public int hidden;
    public static int shared;
    public const int Max = 3;
}", BaseGuid),
            ("Runtime/Rig.cs", @"
using UnityEngine;
namespace Egg
{
    public sealed class Rig : RigBase
    {
        [SerializeField] Transform m_Head;
        float m_Private;
        public readonly int ro;
        [field: SerializeField] public float Speed { get; set; }
        public float Computed => 1f;
    }
}", RigGuid),
            ("Runtime/Orphan.cs", "public class NotOrphan : UnityEngine.MonoBehaviour { public int x; }", OrphanGuid),
        }, new[] { MaterialGuid });

        const string Good = @"%YAML 1.1
%TAG !u! tag:unity3d.com,2011:
--- !u!1 &100
GameObject:
  m_ObjectHideFlags: 0
  m_Component:
  - component: {fileID: 200}
  - component: {fileID: 300}
  m_Name: Rig
--- !u!4 &200
Transform:
  m_GameObject: {fileID: 100}
  m_Father: {fileID: 0}
  m_Children: []
--- !u!114 &300
MonoBehaviour:
  m_ObjectHideFlags: 0
  m_CorrespondingSourceObject: {fileID: 0}
  m_PrefabInstance: {fileID: 0}
  m_PrefabAsset: {fileID: 0}
  m_GameObject: {fileID: 100}
  m_Enabled: 1
  m_EditorHideFlags: 0
  m_Script: {fileID: 11500000, guid: bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb, type: 3}
  m_Name:
  m_EditorClassIdentifier:
  m_Head: {fileID: 200}
  m_Weight: 0.5
  count: 2
  <Speed>k__BackingField: 1
--- !u!23 &400
MeshRenderer:
  m_GameObject: {fileID: 100}
  m_Materials:
  - {fileID: 2100000, guid: cccccccccccccccccccccccccccccccc, type: 2}
  - {fileID: 10303, guid: 0000000000000000f000000000000000, type: 0}
";

        [Test]
        public void AGoodPrefabPasses()
        {
            var checker = Synthetic();
            Assert.That(checker.Scripts[RigGuid].Fields, Is.EquivalentTo(new[] { "m_Head", "<Speed>k__BackingField", "m_Weight", "count" }));
            var problems = checker.Check("Good.prefab", Good);
            Assert.That(problems, Is.Empty, string.Join("\n", problems));
        }

        [TestCase("guid: bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb, type: 3}", "guid: eeeeeeeeeeeeeeeeeeeeeeeeeeeeeeee, type: 3}", "which no script of the package declares (a missing script)")]
        [TestCase("guid: bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb, type: 3}", "guid: dddddddddddddddddddddddddddddddd, type: 3}", "declares no class named like the file")]
        [TestCase("  count: 2\n", "  cuont: 2\n", "Rig has no serialized field 'cuont'")]
        [TestCase("  count: 2\n", "  m_Private: 2\n", "Rig has no serialized field 'm_Private'")]
        [TestCase("  count: 2\n", "  hidden: 2\n", "Rig has no serialized field 'hidden'")]
        [TestCase("  count: 2\n", "  shared: 2\n", "Rig has no serialized field 'shared'")]
        [TestCase("  count: 2\n", "  ro: 2\n", "Rig has no serialized field 'ro'")]
        [TestCase("  count: 2\n", "  Computed: 2\n", "Rig has no serialized field 'Computed'")]
        [TestCase("  m_Head: {fileID: 200}", "  m_Head: {fileID: 201}", "{fileID: 201} names no document of this file")]
        [TestCase("  - component: {fileID: 300}", "  - component: {fileID: 3000}", "{fileID: 3000} names no document")]
        [TestCase("guid: cccccccccccccccccccccccccccccccc, type: 2}", "guid: 1234567890abcdef1234567890abcdef, type: 2}", "guid 1234567890abcdef1234567890abcdef is declared by no .meta")]
        [TestCase("--- !u!23 &400", "--- !u!23 &300", "two documents share the fileID &300")]
        [TestCase("  m_Script: {fileID: 11500000, guid: bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb, type: 3}\n", "", "has no m_Script")]
        [TestCase("%YAML 1.1\n", "", "not Unity YAML")]
        [TestCase("--- !u!4 &200", "--- !u!4 200", "malformed document header")]
        public void EachKindOfBrokenReferenceIsReported(string from, string to, string expected)
        {
            Assert.That(Good.Contains(from), Is.True, "the mutation must apply: " + from);
            var problems = Synthetic().Check("Bad.prefab", Good.Replace(from, to));
            Assert.That(problems, Has.Some.Contains(expected), string.Join("\n", problems));
            // One mistake, one report (a dropped header also leaves the next lines outside any document).
            if (!expected.StartsWith("malformed", StringComparison.Ordinal))
                Assert.That(problems.Count, Is.EqualTo(1), string.Join("\n", problems));
        }
    }
}
