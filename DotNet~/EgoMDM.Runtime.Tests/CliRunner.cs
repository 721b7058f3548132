using System;
using System.IO;
using EgoMDM.Cli;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>Runs `egomdm` in-process, as a shell would, with its stdout and stderr captured.</summary>
    static class CliRunner
    {
        public static int Run(out string stdout, out string stderr, params string[] args)
        {
            TextWriter oldOut = Console.Out, oldErr = Console.Error;
            var o = new StringWriter();
            var e = new StringWriter();
            Console.SetOut(o);
            Console.SetError(e);
            try { return Program.Main(args); }
            finally
            {
                Console.SetOut(oldOut);
                Console.SetError(oldErr);
                stdout = o.ToString();
                stderr = e.ToString();
            }
        }
    }
}
