using System;
using System.Collections.Generic;
using System.Globalization;
using System.Text;

namespace EgoMDM.Core
{
    /// <summary>
    /// A small strict JSON reader (RFC 8259) for the files the package loads at start-up (egomdm.json), written
    /// here because Unity's .NET profile has no System.Text.Json. Accepts exactly the RFC grammar: no comments,
    /// no trailing commas, no single quotes, no NaN/Infinity, no leading zeros or '+', no control characters in
    /// strings, no duplicate keys, nothing after the top-level value. Depth and document size are bounded so that
    /// a hostile or corrupt file is refused instead of exhausting the stack or memory; numbers that overflow a
    /// double are refused rather than read as infinity. Every refusal is a <see cref="JsonParseException"/> with
    /// line and column. Load-time only: it allocates.
    /// </summary>
    public sealed class JsonReader
    {
        /// <summary>Deepest nesting of arrays and objects accepted (egomdm.json needs 3).</summary>
        public const int DefaultMaxDepth = 64;
        /// <summary>Largest document accepted, in characters (egomdm.json is about 10 kB).</summary>
        public const int DefaultMaxLength = 16 * 1024 * 1024;

        readonly string _s;
        readonly int _maxDepth;
        int _pos;
        int _line = 1;
        int _lineStart;

        JsonReader(string text, int maxDepth)
        {
            _s = text;
            _maxDepth = maxDepth;
        }

        /// <summary>Parses one JSON document; throws <see cref="JsonParseException"/> on anything the RFC refuses.</summary>
        public static JsonValue Parse(string text, int maxDepth = DefaultMaxDepth, int maxLength = DefaultMaxLength)
        {
            if (text == null) throw new ArgumentNullException(nameof(text));
            if (text.Length > maxLength)
                throw new JsonParseException($"the document has {text.Length} characters, more than the {maxLength} this reader accepts", 1, 1);
            var r = new JsonReader(text, maxDepth);
            if (r._pos < text.Length && text[0] == '\uFEFF') { r._pos = 1; r._lineStart = 1; } // byte-order mark
            r.SkipWhitespace();
            if (r._pos >= text.Length) throw r.Error("the document is empty (expected a JSON value)");
            JsonValue v = r.ReadValue(0);
            r.SkipWhitespace();
            if (r._pos < text.Length)
                throw r.Error($"unexpected {Describe(text[r._pos])} after the end of the top-level value");
            return v;
        }

        JsonParseException Error(string reason) => new JsonParseException(reason, _line, _pos - _lineStart + 1);
        JsonParseException ErrorAt(string reason, int line, int column) => new JsonParseException(reason, line, column);

        static string Describe(char c)
        {
            if (c < 0x20 || c == 0x7f) return $"control character U+{(int)c:X4}";
            return $"'{c}'";
        }

        void SkipWhitespace()
        {
            while (_pos < _s.Length)
            {
                char c = _s[_pos];
                if (c == ' ' || c == '\t' || c == '\r') _pos++;
                else if (c == '\n') { _pos++; _line++; _lineStart = _pos; }
                else break;
            }
        }

        JsonValue ReadValue(int depth)
        {
            if (_pos >= _s.Length) throw Error("unexpected end of the document (expected a value)");
            char c = _s[_pos];
            switch (c)
            {
                case '{': return ReadObject(depth + 1);
                case '[': return ReadArray(depth + 1);
                case '"':
                {
                    int line = _line, col = _pos - _lineStart + 1;
                    return JsonValue.String(ReadString(), line, col);
                }
                case 't': return ReadLiteral("true", JsonKind.True);
                case 'f': return ReadLiteral("false", JsonKind.False);
                case 'n': return ReadLiteral("null", JsonKind.Null);
                default:
                    if (c == '-' || (c >= '0' && c <= '9')) return ReadNumber();
                    if (c == 'N' || c == 'I')
                        throw Error("NaN and Infinity are not JSON numbers (Python's json writes them for non-finite floats: the values that were exported are not finite)");
                    if (c == '\'') throw Error("strings must use double quotes");
                    throw Error($"unexpected {Describe(c)} (expected a value: object, array, string, number, true, false or null)");
            }
        }

        JsonValue ReadLiteral(string word, JsonKind kind)
        {
            int line = _line, col = _pos - _lineStart + 1;
            if (string.CompareOrdinal(_s, _pos, word, 0, word.Length) != 0)
                throw Error($"unexpected {Describe(_s[_pos])} (expected a value; did you mean '{word}'?)");
            _pos += word.Length;
            return JsonValue.Literal(kind, line, col);
        }

        JsonValue ReadObject(int depth)
        {
            int line = _line, col = _pos - _lineStart + 1;
            if (depth > _maxDepth) throw Error($"nesting deeper than {_maxDepth} levels");
            _pos++; // {
            var members = new List<KeyValuePair<string, JsonValue>>();
            var keys = new HashSet<string>(StringComparer.Ordinal);
            SkipWhitespace();
            if (_pos < _s.Length && _s[_pos] == '}') { _pos++; return JsonValue.Object(members, line, col); }
            while (true)
            {
                SkipWhitespace();
                if (_pos >= _s.Length) throw Error($"unexpected end of the document in the object that starts at line {line}, column {col}");
                if (_s[_pos] == '}') throw Error("trailing comma before '}'");
                if (_s[_pos] != '"') throw Error($"unexpected {Describe(_s[_pos])} (expected a member name in double quotes)");
                int keyLine = _line, keyCol = _pos - _lineStart + 1;
                string key = ReadString();
                if (!keys.Add(key)) throw ErrorAt($"duplicate member name \"{key}\"", keyLine, keyCol);
                SkipWhitespace();
                if (_pos >= _s.Length) throw Error($"unexpected end of the document after the member name \"{key}\"");
                if (_s[_pos] != ':') throw Error($"unexpected {Describe(_s[_pos])} (expected ':' after the member name \"{key}\")");
                _pos++;
                SkipWhitespace();
                members.Add(new KeyValuePair<string, JsonValue>(key, ReadValue(depth)));
                SkipWhitespace();
                if (_pos >= _s.Length) throw Error($"unexpected end of the document in the object that starts at line {line}, column {col}");
                char c = _s[_pos];
                if (c == ',') { _pos++; continue; }
                if (c == '}') { _pos++; return JsonValue.Object(members, line, col); }
                throw Error($"unexpected {Describe(c)} (expected ',' or '}}' in the object)");
            }
        }

        JsonValue ReadArray(int depth)
        {
            int line = _line, col = _pos - _lineStart + 1;
            if (depth > _maxDepth) throw Error($"nesting deeper than {_maxDepth} levels");
            _pos++; // [
            var items = new List<JsonValue>();
            SkipWhitespace();
            if (_pos < _s.Length && _s[_pos] == ']') { _pos++; return JsonValue.Array(items, line, col); }
            while (true)
            {
                SkipWhitespace();
                if (_pos >= _s.Length) throw Error($"unexpected end of the document in the array that starts at line {line}, column {col}");
                if (_s[_pos] == ']') throw Error("trailing comma before ']'");
                items.Add(ReadValue(depth));
                SkipWhitespace();
                if (_pos >= _s.Length) throw Error($"unexpected end of the document in the array that starts at line {line}, column {col}");
                char c = _s[_pos];
                if (c == ',') { _pos++; continue; }
                if (c == ']') { _pos++; return JsonValue.Array(items, line, col); }
                throw Error($"unexpected {Describe(c)} (expected ',' or ']' in the array)");
            }
        }

        string ReadString()
        {
            int startLine = _line, startCol = _pos - _lineStart + 1;
            _pos++; // opening quote
            StringBuilder sb = null;
            int runStart = _pos;
            while (true)
            {
                if (_pos >= _s.Length)
                    throw ErrorAt("unterminated string (no closing '\"')", startLine, startCol);
                char c = _s[_pos];
                if (c == '"')
                {
                    string result = sb == null ? _s.Substring(runStart, _pos - runStart)
                        : sb.Append(_s, runStart, _pos - runStart).ToString();
                    _pos++;
                    return result;
                }
                if (c < 0x20)
                    throw Error($"{Describe(c)} inside a string (write it as an escape such as \\n)");
                if (c != '\\') { _pos++; continue; }

                sb ??= new StringBuilder();
                sb.Append(_s, runStart, _pos - runStart);
                if (_pos + 1 >= _s.Length) throw ErrorAt("unterminated string (no closing '\"')", startLine, startCol);
                char e = _s[_pos + 1];
                switch (e)
                {
                    case '"': sb.Append('"'); _pos += 2; break;
                    case '\\': sb.Append('\\'); _pos += 2; break;
                    case '/': sb.Append('/'); _pos += 2; break;
                    case 'b': sb.Append('\b'); _pos += 2; break;
                    case 'f': sb.Append('\f'); _pos += 2; break;
                    case 'n': sb.Append('\n'); _pos += 2; break;
                    case 'r': sb.Append('\r'); _pos += 2; break;
                    case 't': sb.Append('\t'); _pos += 2; break;
                    case 'u':
                    {
                        int unit = ReadHex4(_pos + 2);
                        _pos += 6;
                        if (unit >= 0xD800 && unit <= 0xDBFF)
                        {
                            // A high surrogate must be followed by an escaped low surrogate.
                            if (_pos + 1 < _s.Length && _s[_pos] == '\\' && _s[_pos + 1] == 'u')
                            {
                                int low = ReadHex4(_pos + 2);
                                if (low < 0xDC00 || low > 0xDFFF)
                                    throw Error($"\\u{unit:X4} (a high surrogate) is not followed by a low surrogate");
                                sb.Append((char)unit).Append((char)low);
                                _pos += 6;
                            }
                            else throw Error($"\\u{unit:X4} (a high surrogate) is not followed by a low surrogate");
                        }
                        else if (unit >= 0xDC00 && unit <= 0xDFFF)
                            throw ErrorAt($"\\u{unit:X4} is a lone low surrogate", _line, _pos - 6 - _lineStart + 1);
                        else sb.Append((char)unit);
                        break;
                    }
                    default:
                        throw Error($"invalid escape '\\{e}' (JSON has \\\" \\\\ \\/ \\b \\f \\n \\r \\t \\uXXXX)");
                }
                runStart = _pos;
            }
        }

        int ReadHex4(int at)
        {
            int v = 0;
            for (int i = 0; i < 4; i++)
            {
                if (at + i >= _s.Length) { _pos = _s.Length; throw Error("\\u escape needs four hex digits, the document ends"); }
                char h = _s[at + i];
                int d = h >= '0' && h <= '9' ? h - '0' : h >= 'a' && h <= 'f' ? h - 'a' + 10 : h >= 'A' && h <= 'F' ? h - 'A' + 10 : -1;
                if (d < 0) { _pos = at + i; throw Error($"\\u escape needs four hex digits, found {Describe(h)}"); }
                v = v * 16 + d;
            }
            return v;
        }

        JsonValue ReadNumber()
        {
            int line = _line, col = _pos - _lineStart + 1;
            int start = _pos;
            if (_s[_pos] == '-')
            {
                _pos++;
                if (_pos < _s.Length && _s[_pos] == 'I')
                    throw Error("NaN and Infinity are not JSON numbers (Python's json writes them for non-finite floats: the values that were exported are not finite)");
            }
            if (_pos >= _s.Length || !IsDigit(_s[_pos])) throw Error("a number needs a digit here");
            if (_s[_pos] == '0')
            {
                _pos++;
                if (_pos < _s.Length && IsDigit(_s[_pos])) throw Error("numbers must not have leading zeros");
            }
            else while (_pos < _s.Length && IsDigit(_s[_pos])) _pos++;
            if (_pos < _s.Length && _s[_pos] == '.')
            {
                _pos++;
                if (_pos >= _s.Length || !IsDigit(_s[_pos])) throw Error("a number needs a digit after the decimal point");
                while (_pos < _s.Length && IsDigit(_s[_pos])) _pos++;
            }
            if (_pos < _s.Length && (_s[_pos] == 'e' || _s[_pos] == 'E'))
            {
                _pos++;
                if (_pos < _s.Length && (_s[_pos] == '+' || _s[_pos] == '-')) _pos++;
                if (_pos >= _s.Length || !IsDigit(_s[_pos])) throw Error("a number needs a digit in its exponent");
                while (_pos < _s.Length && IsDigit(_s[_pos])) _pos++;
            }
            string text = _s.Substring(start, _pos - start);
            // The grammar above is stricter than double.Parse, so Parse only converts.
            double value;
            try { value = double.Parse(text, NumberStyles.Float, CultureInfo.InvariantCulture); }
            catch (OverflowException) { value = double.PositiveInfinity; } // older runtimes (Mono) throw instead
            if (double.IsInfinity(value) || double.IsNaN(value))
                throw ErrorAt($"the number {Shorten(text)} is outside the range of a double (about ±1.8e308)", line, col);
            return JsonValue.Number(value, text, line, col);
        }

        static string Shorten(string s) => s.Length <= 40 ? s : s.Substring(0, 37) + "...";

        static bool IsDigit(char c) => c >= '0' && c <= '9';
    }
}
