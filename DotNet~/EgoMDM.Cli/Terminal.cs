using System;
using Spectre.Console;

namespace EgoMDM.Cli
{
    /// <summary>
    /// Spectre consoles over the current Console.Out / Console.Error (created per use, so redirections made by a
    /// host or a test are honoured). Redirected output has no terminal width; tables get 160 columns instead
    /// of Spectre's 80 so that they do not wrap in logs.
    /// </summary>
    public static class Terminal
    {
        public static IAnsiConsole Out() => Create(Console.Out, Console.IsOutputRedirected);
        public static IAnsiConsole Error() => Create(Console.Error, Console.IsErrorRedirected);

        static IAnsiConsole Create(System.IO.TextWriter writer, bool redirected)
        {
            IAnsiConsole console = AnsiConsole.Create(new AnsiConsoleSettings { Out = new AnsiConsoleOutput(writer) });
            if (redirected) console.Profile.Width = 160;
            return console;
        }
    }
}
