using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace EgoMDM.Tests.Editor.Unity
{
    /// <summary>The package's body prefab loads from the package and finds its references: its component and the bundled model.</summary>
    public class BodyPrefabTests
    {
        const string PrefabPath = "Packages/com.egomdm.body/Runtime/Prefabs/EgoMDM Body.prefab";
        const string ModelsFolder = "Packages/com.egomdm.body/Runtime/Models/";

        [Test]
        public void ThePrefabLoadsWithItsBodyComponent()
        {
            var prefab = AssetDatabase.LoadAssetAtPath<GameObject>(PrefabPath);
            Assert.IsNotNull(prefab, PrefabPath);
            Assert.IsNotNull(prefab.GetComponent<EgoMDMBody>(), "EgoMDMBody on the prefab's root");
        }

        [Test]
        public void ThePrefabHasNoMissingScript()
        {
            var prefab = AssetDatabase.LoadAssetAtPath<GameObject>(PrefabPath);
            Assert.IsNotNull(prefab, PrefabPath);
            foreach (Component component in prefab.GetComponentsInChildren<Component>(true))
                Assert.IsNotNull(component, "a component of the prefab has a missing script");
        }

        // The serialized fields of EgoMDMBody that hold the bundled model (unity-inference's names).
        [TestCase("m_EncoderModel", "egomdm_encoder.onnx")]
        [TestCase("m_DenoiserModel", "egomdm_denoiser.onnx")]
        [TestCase("m_ModelManifest", "egomdm.json")]
        public void ThePrefabReferencesTheBundledModel(string field, string file)
        {
            var prefab = AssetDatabase.LoadAssetAtPath<GameObject>(PrefabPath);
            Assert.IsNotNull(prefab, PrefabPath);
            var serialized = new SerializedObject(prefab.GetComponent<EgoMDMBody>());
            SerializedProperty property = serialized.FindProperty(field);
            Assert.IsNotNull(property, "EgoMDMBody." + field);
            Assert.AreEqual(SerializedPropertyType.ObjectReference, property.propertyType);
            Assert.IsNotNull(property.objectReferenceValue, field + " is assigned");
            Assert.AreEqual(ModelsFolder + file, AssetDatabase.GetAssetPath(property.objectReferenceValue));
        }

        [TestCase("egomdm_encoder.onnx")]
        [TestCase("egomdm_denoiser.onnx")]
        [TestCase("egomdm.json")]
        public void TheBundledModelFilesImport(string file)
        {
            Assert.IsNotNull(AssetDatabase.LoadAssetAtPath<Object>(ModelsFolder + file), ModelsFolder + file);
        }
    }
}
