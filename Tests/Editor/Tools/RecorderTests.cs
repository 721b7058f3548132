using System;
using EgoMDM.Core;
using NUnit.Framework;
using UnityEngine;

namespace EgoMDM.Tests.Editor.Tools
{
    /// <summary>The recorder component in edit mode: it wraps the body's source without changing what it reads and
    /// refuses to record outside play mode. Recording itself is LiveRecording's (.NET tests).</summary>
    public class RecorderTests
    {
        sealed class FixedSource : IDeviceSource
        {
            public void Read(Span<DeviceReading> readings)
            {
                for (int d = 0; d < readings.Length; d++)
                    readings[d] = new DeviceReading { connected = true, isTracked = d != 1, position = new Vec3(d, 1, 0), rotation = Quat.Identity, timestamp = 2.0 };
            }
        }

        [Test]
        public void TheRecordingSourcePassesReadingsThroughAndHandsThemOn()
        {
            var source = new RecordingDeviceSource(new FixedSource());
            int heard = 0;
            source.Listener = r => { heard++; Assert.AreEqual(3, r.Length); Assert.IsFalse(r[1].isTracked); };
            var readings = new DeviceReading[3];
            source.Read(readings);
            Assert.AreEqual(1, heard);
            Assert.AreEqual(1, source.ReadCount);
            Assert.AreEqual(2f, readings[2].position.x);
            Assert.AreEqual(2f, source.LastReadings[2].position.x);
            Assert.Throws<ArgumentNullException>(() => new RecordingDeviceSource(null));
        }

        [Test]
        public void OutsidePlayModeTheRecorderRefusesWithAReasonAndWritesNothing()
        {
            EgoMDMBody body = ToolTestFiles.InstantiateBody();
            try
            {
                body.deviceSource = new FixedSource();
                var recorder = body.gameObject.AddComponent<EgoMDMRecorder>();
                recorder.folder = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "egomdm-never-" + Guid.NewGuid().ToString("N"));
                Assert.IsFalse(recorder.StartRecording());
                StringAssert.Contains("play mode", recorder.lastError);
                Assert.IsFalse(recorder.isRecording);
                Assert.IsFalse(System.IO.Directory.Exists(recorder.folder));
            }
            finally
            {
                UnityEngine.Object.DestroyImmediate(body.gameObject);
            }
        }
    }
}
