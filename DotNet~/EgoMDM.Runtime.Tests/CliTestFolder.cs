using System;
using System.IO;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// What every CLI test class needs once: a scratch folder of its own (removed afterwards) and a tiny model folder,
    /// and the CLI run in-process. Subclasses add their own one-time setup after this one's (NUnit runs base first).
    /// </summary>
    public abstract class CliTestFolder
    {
        protected string _dir;
        protected TinyModelFolder _model;

        protected abstract string FolderPrefix { get; }

        [OneTimeSetUp]
        public void CreateFolderAndModel()
        {
            _dir = Path.Combine(Path.GetTempPath(), FolderPrefix + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(_dir);
            _model = new TinyModelFolder().Write();
        }

        [OneTimeTearDown]
        public void DeleteFolderAndModel()
        {
            _model.Dispose();
            try { Directory.Delete(_dir, true); } catch (IOException) { }
        }

        protected string PathOf(string name) => Path.Combine(_dir, name);

        protected static int Run(out string stdout, out string stderr, params string[] args) => CliRunner.Run(out stdout, out stderr, args);
    }
}
