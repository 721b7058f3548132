using System;
using System.IO;
using System.Text;
using System.Threading;

namespace EgoMDM.Core
{
    /// <summary>
    /// Bakes a replay's poses to BVH through <see cref="BvhWriter"/> (the same bytes as
    /// <see cref="BvhWriter.Write(TextWriter, in BodyShape, ReadOnlySpan{BodyPose}, float)"/>), with progress per
    /// frame line and cancellation. <see cref="WriteFile"/> replaces the file whole or not at all: a cancelled or
    /// failed bake leaves an existing file as it was and no fragment.
    /// </summary>
    public static class BvhBake
    {
        public static void Write(TextWriter writer, in BodyShape shape, ReadOnlySpan<BodyPose> poses, float fps,
            CancellationToken cancel = default, Action<float> progress = null)
        {
            if (writer == null) throw new ArgumentNullException(nameof(writer));
            CheckFps(fps);
            cancel.ThrowIfCancellationRequested();
            // The hierarchy's line count, from the same writer with no frames, tells which lines are frames.
            var header = new LineCounter(TextWriter.Null, 0, 0, default);
            BvhWriter.Write(header, shape, ReadOnlySpan<BodyPose>.Empty, fps);
            var counter = new LineCounter(writer, header.Lines, poses.Length, new BakeProgress(cancel, progress));
            BvhWriter.Write(counter, shape, poses, fps);
            counter.Flush();
            new BakeProgress(cancel, progress).At(poses.Length, poses.Length);
        }

        public static void WriteFile(string path, in BodyShape shape, ReadOnlySpan<BodyPose> poses, float fps,
            CancellationToken cancel = default, Action<float> progress = null)
        {
            CheckFps(fps);
            using (AtomicFile file = AtomicFile.Create(path))
            {
                using (var sw = new StreamWriter(file.Stream, new UTF8Encoding(false), 1 << 16, leaveOpen: true) { NewLine = "\n" })
                    Write(sw, shape, poses, fps, cancel, progress);
                file.Commit();
            }
        }

        static void CheckFps(float fps)
        {
            if (!(fps > 0f) || float.IsInfinity(fps)) throw new ArgumentOutOfRangeException(nameof(fps), fps, "a frame rate is a positive number of frames per second");
        }

        /// <summary>Passes text through, counting lines; each frame line reports progress and checks the token.</summary>
        sealed class LineCounter : TextWriter
        {
            readonly TextWriter _inner;
            readonly int _headerLines, _frames;
            readonly BakeProgress _progress;
            public int Lines;

            public LineCounter(TextWriter inner, int headerLines, int frames, BakeProgress progress)
                : base(System.Globalization.CultureInfo.InvariantCulture)
            {
                _inner = inner;
                _headerLines = headerLines;
                _frames = frames;
                _progress = progress;
            }

            public override Encoding Encoding => _inner.Encoding;

            public override void Write(char value)
            {
                _inner.Write(value);
                if (value == '\n') Line();
            }

            public override void Write(string value)
            {
                if (value == null) return;
                _inner.Write(value);
                foreach (char c in value) if (c == '\n') Line();
            }

            public override void Write(char[] buffer, int index, int count)
            {
                _inner.Write(buffer, index, count);
                for (int i = index; i < index + count; i++) if (buffer[i] == '\n') Line();
            }

            void Line()
            {
                Lines++;
                int frame = Lines - _headerLines;
                if (frame > 0 && frame < _frames) _progress.At(frame, _frames);
            }

            public override void Flush() => _inner.Flush();
        }
    }
}
