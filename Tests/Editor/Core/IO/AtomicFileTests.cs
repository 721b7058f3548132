using System;
using System.IO;
using System.Text;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>Replacing files whole or not at all: the writers' outputs and the temporary files they leave (none).</summary>
    public class AtomicFileTests
    {
        string _dir;

        [SetUp]
        public void SetUp()
        {
            _dir = Path.Combine(Path.GetTempPath(), "egomdm-atomic-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(_dir);
        }

        [TearDown]
        public void TearDown()
        {
            try { Directory.Delete(_dir, true); }
            catch (IOException) { }
        }

        string[] Names()
        {
            string[] files = Directory.GetFiles(_dir);
            for (int i = 0; i < files.Length; i++) files[i] = Path.GetFileName(files[i]);
            Array.Sort(files, StringComparer.Ordinal);
            return files;
        }

        static void WriteText(AtomicFile file, string text)
        {
            byte[] b = Encoding.UTF8.GetBytes(text);
            file.Stream.Write(b, 0, b.Length);
        }

        [Test]
        public void CommitReplacesTheTargetWhole()
        {
            string path = Path.Combine(_dir, "out.txt");
            File.WriteAllText(path, "previous");
            using (AtomicFile file = AtomicFile.Create(path))
            {
                WriteText(file, "new content");
                StringAssert.StartsWith(".out.txt.", Path.GetFileName(file.TemporaryPath));
                Assert.AreEqual(_dir, Path.GetDirectoryName(file.TemporaryPath), "same folder, so the rename is atomic");
                Assert.AreEqual("previous", File.ReadAllText(path), "the target is untouched until the commit");
                file.Commit();
            }
            Assert.AreEqual("new content", File.ReadAllText(path));
            CollectionAssert.AreEqual(new[] { "out.txt" }, Names(), "no temporary file left");

            string fresh = Path.Combine(_dir, "fresh.txt");
            using (AtomicFile file = AtomicFile.Create(fresh))
            {
                WriteText(file, "first");
                file.Commit();
            }
            Assert.AreEqual("first", File.ReadAllText(fresh), "a missing target is created");
        }

        [Test]
        public void AnAbandonedWriteLeavesTheTargetAndNoTemporaryFile()
        {
            string path = Path.Combine(_dir, "out.txt");
            File.WriteAllText(path, "previous");
            using (AtomicFile file = AtomicFile.Create(path)) WriteText(file, "half of it");
            Assert.AreEqual("previous", File.ReadAllText(path));
            CollectionAssert.AreEqual(new[] { "out.txt" }, Names());
            Assert.Throws<InvalidOperationException>(() =>
            {
                using (AtomicFile file = AtomicFile.Create(path))
                {
                    WriteText(file, "x");
                    throw new InvalidOperationException("the writer failed");
                }
            });
            Assert.AreEqual("previous", File.ReadAllText(path));
            CollectionAssert.AreEqual(new[] { "out.txt" }, Names());
        }

        [Test]
        public void AFailingSessionWriteKeepsThePreviousFile()
        {
            string path = Path.Combine(_dir, "s.egosession");
            Session good = SessionTestData.GoldenSession();
            SessionWriter.WriteFile(path, good);
            byte[] before = File.ReadAllBytes(path);
            Session bad = SessionTestData.GoldenSession();
            bad.metadata.devices.Clear();  // refused by the writer after the file was opened
            Assert.Throws<ArgumentException>(() => SessionWriter.WriteFile(path, bad));
            CollectionAssert.AreEqual(before, File.ReadAllBytes(path));
            CollectionAssert.AreEqual(new[] { "s.egosession" }, Names());
        }

        [Test]
        public void BadTargetsFailBeforeAnythingIsWritten()
        {
            Assert.Throws<DirectoryNotFoundException>(() => AtomicFile.Create(Path.Combine(_dir, "missing", "x.bvh")));
            Assert.Throws<IOException>(() => AtomicFile.Create(_dir));
            string bvh = Path.Combine(_dir, "missing", "x.bvh");
            Assert.Throws<DirectoryNotFoundException>(() =>
                BvhWriter.WriteFile(bvh, BodyShape.Default, new[] { Vec3.Zero }, new Quat[Skeleton.JointCount]));
            CollectionAssert.IsEmpty(Names());
        }

        [Test]
        public void BvhFileEqualsTheTextAndReplacesAnOlderOne()
        {
            string path = Path.Combine(_dir, "walk.bvh");
            File.WriteAllText(path, new string('x', 100000));
            var roots = new[] { new Vec3(0.1f, 0.9f, 0.2f), new Vec3(0.2f, 0.9f, 0.3f) };
            var rots = new Quat[2 * Skeleton.JointCount];
            for (int i = 0; i < rots.Length; i++) rots[i] = Quat.AxisAngle(Vec3.UnitY, 0.01f * i);
            BvhWriter.WriteFile(path, BodyShape.Default, roots, rots);
            Assert.AreEqual(BvhWriter.ToText(BodyShape.Default, roots, rots), File.ReadAllText(path));
            CollectionAssert.AreEqual(new[] { "walk.bvh" }, Names());
        }

        [Test]
        public void TemporaryNamesAreRecognised()
        {
            using (AtomicFile file = AtomicFile.Create(Path.Combine(_dir, "a.png")))
                Assert.IsTrue(AtomicFile.IsTemporaryName(Path.GetFileName(file.TemporaryPath)));
            Assert.IsFalse(AtomicFile.IsTemporaryName("a.png"));
            Assert.IsFalse(AtomicFile.IsTemporaryName(".hidden"));
        }
    }
}
