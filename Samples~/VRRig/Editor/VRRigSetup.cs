using Unity.XR.CoreUtils;
using UnityEditor;
using UnityEngine;
using UnityEngine.InputSystem;
using UnityEngine.InputSystem.XR;

namespace EgoMDM.Samples.VRRig
{
    /// <summary>
    /// One click from an empty scene to a body that follows the headset and controllers: an XR Origin (XR Core Utils)
    /// in floor tracking mode, its camera driven by the HMD through the Input System, and the package's
    /// <c>EgoMDM Body</c> prefab with its tracking space set to the origin's camera floor offset.
    /// </summary>
    public static class VRRigSetup
    {
        public const string MenuPath = "Tools/EgoMDM/Create VR Rig";
        public const string BodyPrefabPath = "Packages/com.egomdm.body/Runtime/Prefabs/EgoMDM Body.prefab";

        [MenuItem(MenuPath)]
        public static void CreateFromMenu()
        {
            Create();
        }

        /// <summary>Builds the rig in the open scene and selects it; returns the body, or null (logged) without the prefab.</summary>
        public static EgoMDMBody Create()
        {
            var prefab = AssetDatabase.LoadAssetAtPath<GameObject>(BodyPrefabPath);
            if (prefab == null)
            {
                Debug.LogError("EgoMDM VR rig: the body prefab is missing at " + BodyPrefabPath + "; is com.egomdm.body installed?");
                return null;
            }

            XROrigin origin = CreateOrigin();
            var bodyObject = (GameObject)PrefabUtility.InstantiatePrefab(prefab);
            Undo.RegisterCreatedObjectUndo(bodyObject, "Create EgoMDM VR Rig");
            var body = bodyObject.GetComponent<EgoMDMBody>();
            if (body == null)
            {
                Debug.LogError("EgoMDM VR rig: the prefab at " + BodyPrefabPath + " has no EgoMDMBody component.", bodyObject);
                return null;
            }
            Undo.RecordObject(body, "Create EgoMDM VR Rig");
            body.trackingSpace = origin.CameraFloorOffsetObject.transform;
            PrefabUtility.RecordPrefabInstancePropertyModifications(body);

            if (Camera.main != null && Camera.main != origin.Camera)
                Debug.LogWarning("EgoMDM VR rig: the scene already had a Main Camera; disable it so the headset's camera renders.", Camera.main);
            Selection.activeGameObject = origin.gameObject;
            return body;
        }

        static XROrigin CreateOrigin()
        {
            var originObject = new GameObject("XR Origin (EgoMDM)");
            Undo.RegisterCreatedObjectUndo(originObject, "Create EgoMDM VR Rig");
            var offset = new GameObject("Camera Offset");
            offset.transform.SetParent(originObject.transform, false);
            var cameraObject = new GameObject("Main Camera") { tag = "MainCamera" };
            cameraObject.transform.SetParent(offset.transform, false);
            var camera = cameraObject.AddComponent<Camera>();
            camera.nearClipPlane = 0.01f;
            cameraObject.AddComponent<AudioListener>();

            // The camera follows the HMD's centre eye, in the same tracking space the body's devices are read in.
            var poseDriver = cameraObject.AddComponent<TrackedPoseDriver>();
            poseDriver.positionInput = new InputActionProperty(new InputAction("Position", binding: "<XRHMD>/centerEyePosition", expectedControlType: "Vector3"));
            poseDriver.rotationInput = new InputActionProperty(new InputAction("Rotation", binding: "<XRHMD>/centerEyeRotation", expectedControlType: "Quaternion"));
            poseDriver.trackingStateInput = new InputActionProperty(new InputAction("Tracking State", binding: "<XRHMD>/trackingState", expectedControlType: "Integer"));

            var origin = originObject.AddComponent<XROrigin>();
            origin.Origin = originObject;
            origin.CameraFloorOffsetObject = offset;
            origin.Camera = camera;
            // Floor mode keeps the floor at y = 0 of the camera floor offset, where the body model stands.
            origin.RequestedTrackingOriginMode = XROrigin.TrackingOriginMode.Floor;
            return origin;
        }
    }
}
