using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using EgoMDM.Core;
using EgoMDM.Onnx;
using Microsoft.ML.OnnxRuntime;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// The core's MotionTensorLayout, which the Sentis backend binds in Unity, against what the bundled ONNX graphs
    /// declare, read by ONNX Runtime (an independent parser): the same names, in the same order, all float32
    /// [batch, width] with a dynamic batch, widths from egomdm.json; and its check refuses what differs.
    /// </summary>
    public class MotionTensorLayoutTests
    {
        static MotionTensorLayout LayoutOf(ModelManifest m) =>
            new MotionTensorLayout(m.ConditionSize, m.StateSize, m.ContextSize, m.SampleSize);

        static void AssertDeclared(IReadOnlyDictionary<string, NodeMetadata> declared, TensorSpec[] specs, string role)
        {
            CollectionAssert.AreEqual(specs.Select(s => s.name).ToArray(), declared.Keys.ToArray(), role + " names and order");
            foreach (TensorSpec spec in specs)
            {
                NodeMetadata node = declared[spec.name];
                Assert.AreEqual(typeof(float), node.ElementType, role + " " + spec.name);
                Assert.AreEqual(new[] { -1, spec.width }, node.Dimensions, role + " " + spec.name + " is [batch, width]");
                Assert.IsNull(spec.Check(role, node.ElementType == typeof(float), node.Dimensions), role + " " + spec.name);
            }
        }

        [Test]
        public void TheLayoutIsWhatTheBundledGraphsDeclare()
        {
            string folder = BundledModel.ModelFolder();
            ModelManifest m = ModelFolder.ReadManifest(folder);
            MotionTensorLayout layout = LayoutOf(m);
            Assert.IsNull(layout.CheckContract());
            Assert.AreEqual(69, layout.condition.width);
            Assert.AreEqual(125, layout.clean.width);
            Assert.AreEqual(1, layout.step.width);
            using var encoder = new InferenceSession(Path.Combine(folder, m.EncoderFile));
            using var denoiser = new InferenceSession(Path.Combine(folder, m.DenoiserFile));
            AssertDeclared(encoder.InputMetadata, layout.EncoderInputs(), "encoder input");
            AssertDeclared(encoder.OutputMetadata, layout.EncoderOutputs(), "encoder output");
            AssertDeclared(denoiser.InputMetadata, layout.DenoiserInputs(), "denoiser input");
            AssertDeclared(denoiser.OutputMetadata, layout.DenoiserOutputs(), "denoiser output");
        }

        [Test]
        public void TheOnnxBackendBindsTheSameLayout()
        {
            using var model = OnnxMotionModel.Load(BundledModel.ModelFolder());
            MotionTensorLayout l = model.Layout;
            Assert.AreEqual(OnnxMotionModel.EncoderCondInput, l.condition.name);
            Assert.AreEqual(OnnxMotionModel.EncoderStateOutput, l.stateOut.name);
            Assert.AreEqual(OnnxMotionModel.DenoiserStepInput, l.step.name);
            Assert.AreEqual(model.StateSize, l.StateSize);
            Assert.AreEqual(model.ContextSize, l.ContextSize);
        }

        [Test]
        public void TheCheckRefusesWhatDiffers()
        {
            var spec = new TensorSpec("x_t", 125);
            Assert.IsNull(spec.Check("denoiser input", true, new[] { 1, 125 }));
            StringAssert.Contains("width 124", spec.Check("denoiser input", true, new[] { -1, 124 }));
            StringAssert.Contains("rank 3", spec.Check("denoiser input", true, new[] { -1, 1, 125 }));
            StringAssert.Contains("fixed batch of 4", spec.Check("denoiser input", true, new[] { 4, 125 }));
            StringAssert.Contains("float32", spec.Check("denoiser input", false, new[] { -1, 125 }));
            Assert.AreEqual(250, spec.Length(2));
            var buffer = new float[250];
            spec.Row(buffer, 1)[0] = 3f;
            Assert.AreEqual(3f, buffer[125]);
            StringAssert.Contains("70 condition", new MotionTensorLayout(70, 256, 256, 125).CheckContract());
            StringAssert.Contains("124 sample", new MotionTensorLayout(69, 256, 256, 124).CheckContract());
        }
    }
}
