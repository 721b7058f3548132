using System;
using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>The kind of a <see cref="JsonValue"/>.</summary>
    public enum JsonKind
    {
        Null = 0,
        False = 1,
        True = 2,
        Number = 3,
        String = 4,
        Array = 5,
        Object = 6,
    }

    /// <summary>
    /// One parsed JSON value (<see cref="JsonReader"/>): a tree of managed objects, read once at load time, never
    /// on the per-frame path. Objects keep their members in document order; a number keeps its source text so
    /// that messages quote it as written.
    /// </summary>
    public sealed class JsonValue
    {
        public JsonKind Kind { get; }
        /// <summary>1-based line and column where the value starts (for messages).</summary>
        public int Line { get; }
        public int Column { get; }

        readonly double _number;
        readonly string _text;
        readonly List<JsonValue> _items;
        readonly List<KeyValuePair<string, JsonValue>> _members;

        JsonValue(JsonKind kind, int line, int column, double number, string text,
            List<JsonValue> items, List<KeyValuePair<string, JsonValue>> members)
        {
            Kind = kind; Line = line; Column = column;
            _number = number; _text = text; _items = items; _members = members;
        }

        internal static JsonValue Literal(JsonKind kind, int line, int column) =>
            new JsonValue(kind, line, column, 0, null, null, null);
        internal static JsonValue Number(double value, string text, int line, int column) =>
            new JsonValue(JsonKind.Number, line, column, value, text, null, null);
        internal static JsonValue String(string value, int line, int column) =>
            new JsonValue(JsonKind.String, line, column, 0, value, null, null);
        internal static JsonValue Array(List<JsonValue> items, int line, int column) =>
            new JsonValue(JsonKind.Array, line, column, 0, null, items, null);
        internal static JsonValue Object(List<KeyValuePair<string, JsonValue>> members, int line, int column) =>
            new JsonValue(JsonKind.Object, line, column, 0, null, null, members);

        /// <summary>The number (finite: the reader refuses numbers outside the double range).</summary>
        public double AsNumber => Kind == JsonKind.Number ? _number : throw new InvalidOperationException("not a JSON number");
        /// <summary>The number as written in the document.</summary>
        public string NumberText => Kind == JsonKind.Number ? _text : throw new InvalidOperationException("not a JSON number");
        /// <summary>The string with its escapes resolved.</summary>
        public string AsString => Kind == JsonKind.String ? _text : throw new InvalidOperationException("not a JSON string");
        public bool IsBool => Kind == JsonKind.True || Kind == JsonKind.False;

        /// <summary>Number of array items or object members; 0 for scalars.</summary>
        public int Count => _items != null ? _items.Count : _members != null ? _members.Count : 0;

        /// <summary>Array item.</summary>
        public JsonValue this[int index] => _items != null ? _items[index] : throw new InvalidOperationException("not a JSON array");

        /// <summary>Object member by position (document order).</summary>
        public KeyValuePair<string, JsonValue> Member(int index) =>
            _members != null ? _members[index] : throw new InvalidOperationException("not a JSON object");

        /// <summary>Object member by name; false when absent or when this is not an object.</summary>
        public bool TryGet(string key, out JsonValue value)
        {
            if (_members != null)
                for (int i = 0; i < _members.Count; i++)
                    if (_members[i].Key == key) { value = _members[i].Value; return true; }
            value = null;
            return false;
        }

        /// <summary>True for an integer-valued number within int's range.</summary>
        public bool TryGetInt32(out int value)
        {
            value = 0;
            if (Kind != JsonKind.Number) return false;
            double d = _number;
            if (d != Math.Floor(d) || d < int.MinValue || d > int.MaxValue) return false;
            value = (int)d;
            return true;
        }
    }
}
