namespace EgoMDM.Cli
{
    /// <summary>Process exit codes, stable for scripts: 0 ok, 1 usage, 2 input error, 3 model error.</summary>
    public static class ExitCode
    {
        public const int Ok = 0;
        public const int Usage = 1;
        public const int Input = 2;
        public const int Model = 3;
    }
}
