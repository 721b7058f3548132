using System;
using System.IO;

namespace EgoMDM.Core
{
    /// <summary>
    /// Replaces a file all at once or not at all: the content goes to a hidden temporary file in the target's
    /// folder (same volume, so the final rename is atomic), is flushed to disk, and only then renamed over the
    /// target. A process killed while writing leaves the previous target intact (and at most a stray
    /// <c>.NAME.*.tmp</c> beside it); a write that fails or is never committed deletes its temporary file.
    /// <code>
    /// using (var file = AtomicFile.Create(path))
    /// {
    ///     Write(file.Stream);
    ///     file.Commit();
    /// }
    /// </code>
    /// </summary>
    public sealed class AtomicFile : IDisposable
    {
        const string TemporarySuffix = ".tmp";

        readonly string _target;
        FileStream _stream;
        bool _committed;

        /// <summary>The temporary file being written; renamed to <see cref="TargetPath"/> by <see cref="Commit"/>.</summary>
        public string TemporaryPath { get; }
        public string TargetPath => _target;
        /// <summary>Where to write the content; closed by <see cref="Commit"/> or <see cref="Dispose"/>.</summary>
        public Stream Stream => _stream ?? throw new ObjectDisposedException(nameof(AtomicFile));

        AtomicFile(string target, string temporary, FileStream stream)
        {
            _target = target;
            TemporaryPath = temporary;
            _stream = stream;
        }

        /// <summary>
        /// Starts replacing <paramref name="path"/> (which need not exist yet; its folder must). Throws what
        /// creating a file there throws (IOException, UnauthorizedAccessException) before anything is touched.
        /// </summary>
        public static AtomicFile Create(string path)
        {
            if (string.IsNullOrEmpty(path)) throw new ArgumentException("no path given", nameof(path));
            string target = Path.GetFullPath(path);
            if (Directory.Exists(target)) throw new IOException($"{path} is a folder, not a file");
            string folder = Path.GetDirectoryName(target);
            string temporary = Path.Combine(folder, "." + Path.GetFileName(target) + "." + Guid.NewGuid().ToString("N").Substring(0, 12) + TemporarySuffix);
            var stream = new FileStream(temporary, FileMode.CreateNew, FileAccess.Write, FileShare.None, 1 << 16);
            return new AtomicFile(target, temporary, stream);
        }

        /// <summary>
        /// Flushes the content to disk and renames it over the target; the target then holds exactly what was
        /// written. On failure the temporary file is deleted and the target left as it was.
        /// </summary>
        public void Commit()
        {
            if (_committed) throw new InvalidOperationException("already committed");
            if (_stream == null) throw new ObjectDisposedException(nameof(AtomicFile));
            try
            {
                // To disk before the rename: otherwise a power cut could persist the rename but not the data.
                _stream.Flush(true);
                _stream.Dispose();
                _stream = null;
                Replace(TemporaryPath, _target);
                _committed = true;
            }
            catch
            {
                Abandon();
                throw;
            }
        }

        static void Replace(string temporary, string target)
        {
            // netstandard2.1 has no File.Move(.., overwrite): File.Replace renames over an existing file
            // (rename(2) on Unix, ReplaceFile on Windows), File.Move creates a missing one.
            if (File.Exists(target))
            {
                File.Replace(temporary, target, null);
                return;
            }
            try
            {
                File.Move(temporary, target);
            }
            catch (IOException) when (File.Exists(target) && File.Exists(temporary))
            {
                File.Replace(temporary, target, null);  // created meanwhile by someone else: still replace it whole
            }
        }

        void Abandon()
        {
            try { _stream?.Dispose(); }
            catch (IOException) { }
            _stream = null;
            try { File.Delete(TemporaryPath); }
            catch (IOException) { }
            catch (UnauthorizedAccessException) { }
        }

        /// <summary>Without <see cref="Commit"/>: the temporary file is deleted and the target left untouched.</summary>
        public void Dispose()
        {
            if (!_committed) Abandon();
        }

        /// <summary>Whether <paramref name="fileName"/> is the name of a temporary file this class writes (for tools cleaning up after a crash).</summary>
        public static bool IsTemporaryName(string fileName) =>
            fileName != null && fileName.Length > 1 && fileName[0] == '.' && fileName.EndsWith(TemporarySuffix, StringComparison.Ordinal);
    }
}
