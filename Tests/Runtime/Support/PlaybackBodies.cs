using System;
using System.Collections.Generic;
using EgoMDM.Core;
using NUnit.Framework;
using UnityEngine;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>
    /// What the session playback tests share: the body prefab instantiated with a test's device source and tracking
    /// space, a moved and turned tracking space, and the evaluation times of a session.
    /// </summary>
    static class PlaybackBodies
    {
        /// <summary>
        /// The body prefab driven by <paramref name="source"/> in <paramref name="space"/>, updated only by
        /// <see cref="EgoMDMBody.Evaluate"/>; its holder goes to <paramref name="created"/> for the tear-down.
        /// </summary>
        public static EgoMDMBody Create(string name, IDeviceSource source, Transform space, List<GameObject> created)
        {
            GameObject prefab = PackageAssets.LoadBodyPrefab();
            Assert.IsNotNull(prefab, "the body prefab " + PackageAssets.BodyPrefabPath + " (play-mode tests run in the editor)");
            // Configured under an inactive parent, so that it starts with the test's source, not the default one.
            var holder = new GameObject(name);
            created.Add(holder);
            holder.SetActive(false);
            GameObject instance = UnityEngine.Object.Instantiate(prefab, holder.transform);
            var body = instance.GetComponent<EgoMDMBody>();
            Assert.IsNotNull(body, "the prefab has an EgoMDMBody");
            body.deviceSource = source;
            body.trackingSpace = space;
            body.manualUpdate = true;
            holder.SetActive(true);
            Assert.IsTrue(body.isReady, name + " started (model loaded, mannequin built)");
            return body;
        }

        /// <summary>A tracking space away from the world's origin and turned, so that a missed transform shows.</summary>
        public static Transform CreateTrackingSpace(List<GameObject> created)
        {
            var space = new GameObject("Tracking Space");
            created.Add(space);
            space.transform.SetPositionAndRotation(new Vector3(1.5f, 0f, -0.5f), Quaternion.Euler(0f, -40f, 0f));
            return space.transform;
        }
    }
}
