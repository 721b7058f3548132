using System;

namespace EgoMDM.Cli
{
    /// <summary>A failure the user can fix; the message says how, the code says which kind (<see cref="ExitCode"/>).</summary>
    public sealed class CliError : Exception
    {
        public int Code { get; }
        public CliError(int code, string message) : base(message) { Code = code; }

        public static CliError Usage(string message) => new CliError(ExitCode.Usage, message);
        public static CliError Input(string message) => new CliError(ExitCode.Input, message);
        public static CliError Model(string message) => new CliError(ExitCode.Model, message);
    }
}
