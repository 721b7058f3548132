namespace UnityEngine
{
    public partial class HumanTrait
    {
        public static string[] MuscleName => throw null;
        public static int MuscleCount => throw null;
    }
}
