namespace UnityEngine
{
    // Used by the RemotePlayers sample (a session shipped as a .bytes TextAsset).
    public partial class TextAsset
    {
        public byte[] bytes => throw null;
    }
}
