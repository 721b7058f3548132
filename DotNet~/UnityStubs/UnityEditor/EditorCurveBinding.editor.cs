using System;

namespace UnityEditor
{
    public partial struct EditorCurveBinding
    {
        public string propertyName;
        public static EditorCurveBinding FloatCurve(string inPath, Type inType, string inPropertyName) => throw null;
    }
}
