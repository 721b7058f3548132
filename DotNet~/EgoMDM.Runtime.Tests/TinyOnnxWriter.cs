using System;
using System.Collections.Generic;
using System.IO;
using System.Text;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// Writes small ONNX graphs (protobuf by hand, onnx.proto field numbers) so the backend's tests own their
    /// models: shapes that are deliberately wrong, and a tiny network whose output C# recomputes independently.
    /// </summary>
    public sealed class TinyOnnxWriter
    {
        readonly List<byte[]> _nodes = new List<byte[]>();
        readonly List<byte[]> _initializers = new List<byte[]>();
        readonly List<byte[]> _inputs = new List<byte[]>();
        readonly List<byte[]> _outputs = new List<byte[]>();

        /// <summary>A float input or output of shape [batch, width] (batch symbolic).</summary>
        public TinyOnnxWriter Input(string name, int width) { _inputs.Add(ValueInfo(name, width)); return this; }
        public TinyOnnxWriter Output(string name, int width) { _outputs.Add(ValueInfo(name, width)); return this; }

        public TinyOnnxWriter Initializer(string name, float[] values, params long[] dims)
        {
            var t = new Proto();
            foreach (long d in dims) t.Varint(1, (ulong)d);
            t.Varint(2, 1); // FLOAT
            t.String(8, name);
            var raw = new byte[values.Length * 4];
            Buffer.BlockCopy(values, 0, raw, 0, raw.Length);
            t.Bytes(9, raw);
            _initializers.Add(t.ToArray());
            return this;
        }

        public TinyOnnxWriter Node(string op, string[] inputs, string output)
        {
            var n = new Proto();
            foreach (string i in inputs) n.String(1, i);
            n.String(2, output);
            n.String(3, output + "_node");
            n.String(4, op);
            _nodes.Add(n.ToArray());
            return this;
        }

        public void Save(string path)
        {
            var g = new Proto();
            foreach (byte[] n in _nodes) g.Bytes(1, n);
            g.String(2, "tiny");
            foreach (byte[] i in _initializers) g.Bytes(5, i);
            foreach (byte[] i in _inputs) g.Bytes(11, i);
            foreach (byte[] o in _outputs) g.Bytes(12, o);
            var opset = new Proto();
            opset.String(1, "");
            opset.Varint(2, 15);
            var m = new Proto();
            m.Varint(1, 8); // ir_version
            m.String(2, "egomdm-tests");
            m.Bytes(7, g.ToArray());
            m.Bytes(8, opset.ToArray());
            File.WriteAllBytes(path, m.ToArray());
        }

        static byte[] ValueInfo(string name, int width)
        {
            var batch = new Proto(); batch.String(2, "batch");
            var w = new Proto(); w.Varint(1, (ulong)width);
            var shape = new Proto(); shape.Bytes(1, batch.ToArray()); shape.Bytes(1, w.ToArray());
            var tensor = new Proto(); tensor.Varint(1, 1); tensor.Bytes(2, shape.ToArray());
            var type = new Proto(); type.Bytes(1, tensor.ToArray());
            var vi = new Proto(); vi.String(1, name); vi.Bytes(2, type.ToArray());
            return vi.ToArray();
        }

        sealed class Proto
        {
            readonly MemoryStream _s = new MemoryStream();
            void Raw(ulong v) { while (v >= 0x80) { _s.WriteByte((byte)(v | 0x80)); v >>= 7; } _s.WriteByte((byte)v); }
            public void Varint(int field, ulong v) { Raw((ulong)(field << 3)); Raw(v); }
            public void Bytes(int field, byte[] b) { Raw((ulong)((field << 3) | 2)); Raw((ulong)b.Length); _s.Write(b, 0, b.Length); }
            public void String(int field, string s) => Bytes(field, Encoding.UTF8.GetBytes(s));
            public byte[] ToArray() => _s.ToArray();
        }
    }
}
