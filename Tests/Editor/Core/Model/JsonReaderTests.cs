using System;
using System.Text;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class JsonReaderTests
    {
        static JsonParseException Refused(string json) => Assert.Throws<JsonParseException>(() => JsonReader.Parse(json));

        [Test]
        public void ReadsEveryKindOfValue()
        {
            JsonValue v = JsonReader.Parse(" {\"a\": [1, -2.5, 3e2, 0, -0.0, 1E-3], \"b\": {\"c\": true, \"d\": false, \"e\": null}, \"s\": \"x\"}\n");
            Assert.AreEqual(JsonKind.Object, v.Kind);
            Assert.AreEqual(3, v.Count);
            Assert.AreEqual("a", v.Member(0).Key);
            Assert.IsTrue(v.TryGet("a", out JsonValue a));
            Assert.AreEqual(6, a.Count);
            Assert.AreEqual(1.0, a[0].AsNumber);
            Assert.AreEqual(-2.5, a[1].AsNumber);
            Assert.AreEqual(300.0, a[2].AsNumber);
            Assert.AreEqual(0.0, a[3].AsNumber);
            Assert.AreEqual(0.001, a[5].AsNumber);
            Assert.AreEqual("3e2", a[2].NumberText);
            Assert.IsTrue(v.TryGet("b", out JsonValue b));
            Assert.IsTrue(b.TryGet("c", out JsonValue c)); Assert.AreEqual(JsonKind.True, c.Kind);
            Assert.IsTrue(b.TryGet("d", out JsonValue d)); Assert.AreEqual(JsonKind.False, d.Kind);
            Assert.IsTrue(b.TryGet("e", out JsonValue e)); Assert.AreEqual(JsonKind.Null, e.Kind);
            Assert.IsFalse(b.TryGet("zz", out _));
            Assert.IsTrue(v.TryGet("s", out JsonValue s)); Assert.AreEqual("x", s.AsString);
        }

        [Test]
        public void ReadsScalarsAndEmptyContainersAtTheTop()
        {
            Assert.AreEqual(42.0, JsonReader.Parse("42").AsNumber);
            Assert.AreEqual("hi", JsonReader.Parse("\"hi\"").AsString);
            Assert.AreEqual(JsonKind.Null, JsonReader.Parse("null").Kind);
            Assert.AreEqual(0, JsonReader.Parse("[]").Count);
            Assert.AreEqual(0, JsonReader.Parse("{ }").Count);
            Assert.AreEqual(1, JsonReader.Parse("\uFEFF[1]").Count, "a byte-order mark is skipped");
        }

        [Test]
        public void ResolvesEveryEscape()
        {
            string s = JsonReader.Parse("\"q\\\" b\\\\ s\\/ \\b\\f\\n\\r\\t \\u00e9 \\u20AC \\ud83d\\ude00\"").AsString;
            Assert.AreEqual("q\" b\\ s/ \b\f\n\r\t \u00e9 \u20ac \ud83d\ude00", s);
        }

        [Test]
        public void KeepsNumbersExactToDoublePrecision()
        {
            // Round-trip text of doubles and floats as Python's json writes them.
            string[] texts = { "0.7576169967651367", "1.0593795576375844e-17", "-1.4779785045616528e-18", "0.0010000000474974513", "1.7976931348623157e308", "5e-324" };
            foreach (string t in texts)
                Assert.AreEqual(double.Parse(t, System.Globalization.CultureInfo.InvariantCulture), JsonReader.Parse(t).AsNumber, t);
        }

        [Test]
        public void RefusesNumbersOutsideTheDoubleRange()
        {
            var e = Refused("[1, 1e400]");
            StringAssert.Contains("1e400 is outside the range of a double", e.Message);
            Assert.AreEqual(1, e.Line); Assert.AreEqual(5, e.Column);
            StringAssert.Contains("outside the range", Refused("-" + new string('9', 400)).Message);
            // Underflow is not an error: it reads as zero (or a denormal), as in every JSON library.
            Assert.AreEqual(0.0, JsonReader.Parse("1e-400").AsNumber);
        }

        [Test]
        public void RefusesNaNAndInfinityWithTheReason()
        {
            foreach (string t in new[] { "[NaN]", "[Infinity]", "[-Infinity]" })
                StringAssert.Contains("NaN and Infinity are not JSON numbers", Refused(t).Message, t);
        }

        [TestCase("", "empty", 1, 1)]
        [TestCase("   \n  ", "empty", 2, 3)]
        [TestCase("{", "unexpected end of the document in the object", 1, 2)]
        [TestCase("[1, 2", "unexpected end of the document in the array", 1, 6)]
        [TestCase("[1,]", "trailing comma before ']'", 1, 4)]
        [TestCase("{\"a\": 1,}", "trailing comma before '}'", 1, 9)]
        [TestCase("{\"a\" 1}", "expected ':'", 1, 6)]
        [TestCase("{a: 1}", "expected a member name in double quotes", 1, 2)]
        [TestCase("{\"a\": 1 \"b\": 2}", "expected ',' or '}'", 1, 9)]
        [TestCase("[1 2]", "expected ',' or ']'", 1, 4)]
        [TestCase("{\"a\": 1, \"a\": 2}", "duplicate member name \"a\"", 1, 10)]
        [TestCase("['x']", "double quotes", 1, 2)]
        [TestCase("\"abc", "unterminated string", 1, 1)]
        [TestCase("\"a\nb\"", "control character U+000A inside a string", 1, 3)]
        [TestCase("\"\\x\"", "invalid escape '\\x'", 1, 2)]
        [TestCase("\"\\u12g4\"", "four hex digits, found 'g'", 1, 6)]
        [TestCase("\"\\u12\"", "four hex digits", 1, 6)]
        [TestCase("\"\\ud800x\"", "high surrogate", 1, 8)]
        [TestCase("\"\\udc00\"", "lone low surrogate", 1, 2)]
        [TestCase("[01]", "leading zeros", 1, 3)]
        [TestCase("[+1]", "unexpected '+'", 1, 2)]
        [TestCase("[.5]", "unexpected '.'", 1, 2)]
        [TestCase("[1.]", "digit after the decimal point", 1, 4)]
        [TestCase("[1e]", "digit in its exponent", 1, 4)]
        [TestCase("[-]", "needs a digit", 1, 3)]
        [TestCase("[tru]", "did you mean 'true'", 1, 2)]
        [TestCase("[nul]", "did you mean 'null'", 1, 2)]
        [TestCase("{} x", "after the end of the top-level value", 1, 4)]
        [TestCase("[1] // comment", "after the end of the top-level value", 1, 5)]
        [TestCase("{\n  \"a\": [1,\n        2,,\n  ]}", "unexpected ','", 3, 11)]
        public void RefusesMalformedDocumentsWithLineAndColumn(string json, string reason, int line, int column)
        {
            var e = Refused(json);
            StringAssert.Contains(reason, e.Message);
            Assert.AreEqual(line, e.Line, e.Message);
            Assert.AreEqual(column, e.Column, e.Message);
            StringAssert.StartsWith($"line {line}, column {column}: ", e.Message);
        }

        [Test]
        public void BoundsTheNesting()
        {
            string ok = new string('[', JsonReader.DefaultMaxDepth) + new string(']', JsonReader.DefaultMaxDepth);
            Assert.AreEqual(JsonKind.Array, JsonReader.Parse(ok).Kind);
            string deep = new string('[', JsonReader.DefaultMaxDepth + 1) + new string(']', JsonReader.DefaultMaxDepth + 1);
            var e = Refused(deep);
            StringAssert.Contains("nesting deeper than 64 levels", e.Message);
            Assert.AreEqual(JsonReader.DefaultMaxDepth + 1, e.Column);
            // Far deeper than the stack would allow recursion to: refused at the limit, no stack overflow.
            StringAssert.Contains("nesting deeper", Refused(new string('[', 1000000)).Message);
            StringAssert.Contains("nesting deeper", Refused(string.Concat(System.Linq.Enumerable.Repeat("{\"a\":", 100))).Message);
        }

        [Test]
        public void BoundsTheSize()
        {
            var sb = new StringBuilder("[");
            for (int i = 0; i < 1000; i++) sb.Append(i == 0 ? "0" : ",0");
            sb.Append(']');
            Assert.AreEqual(1000, JsonReader.Parse(sb.ToString()).Count);
            var e = Assert.Throws<JsonParseException>(() => JsonReader.Parse(sb.ToString(), maxLength: 100));
            StringAssert.Contains("more than the 100 this reader accepts", e.Message);
        }

        [Test]
        public void ReportsLinesAfterCarriageReturnLineFeeds()
        {
            var e = Refused("{\r\n\"a\": 1,\r\n\"b\": ?\r\n}");
            Assert.AreEqual(3, e.Line);
            Assert.AreEqual(6, e.Column);
        }

        [Test]
        public void IntegersConvertOnlyWhenExact()
        {
            Assert.IsTrue(JsonReader.Parse("60").TryGetInt32(out int v)); Assert.AreEqual(60, v);
            Assert.IsTrue(JsonReader.Parse("6e1").TryGetInt32(out v)); Assert.AreEqual(60, v);
            Assert.IsFalse(JsonReader.Parse("60.5").TryGetInt32(out _));
            Assert.IsFalse(JsonReader.Parse("3e9").TryGetInt32(out _));
            Assert.IsFalse(JsonReader.Parse("\"60\"").TryGetInt32(out _));
        }
    }
}
