using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;
using System.Text.Json;
using EgoMDM.Core;
using Spectre.Console;

namespace EgoMDM.Cli
{
    /// <summary>The seed's metrics (section 3) per session and over all, as a console table or JSON.</summary>
    public static class MetricsReport
    {
        public sealed class Row
        {
            public string Name;
            public MetricResults Metrics;
            public TrackerCounters Counters;
        }

        static string F(double v) => v.ToString("0.00", CultureInfo.InvariantCulture);
        static string F1(double v) => v.ToString("0.0", CultureInfo.InvariantCulture);

        static readonly string[] Headers = { "frames", "MPJPE", "UPE", "LPE", "HPE", "RPE", "MPJVE", "Jitter", "Skate", "Ground", "HPE-masked" };
        /// <summary>Below this console width the table is turned (metrics as rows, sessions as numbered columns).</summary>
        public const int WideLayoutWidth = 130;

        public static Table Table(IReadOnlyList<Row> rows, Row overall, string caption, int consoleWidth = 160)
        {
            var all = new List<Row>(rows);
            if (overall != null && rows.Count > 1) all.Add(overall);
            var table = new Table().Border(TableBorder.Rounded);
            table.Title = new TableTitle(caption);
            string units = "cm; MPJVE cm/s; Jitter 10^2 m/s^3; no alignment; 60 fps";
            if (consoleWidth >= WideLayoutWidth)
            {
                table.AddColumn("session");
                foreach (string h in Headers) table.AddColumn(new TableColumn(h).RightAligned());
                for (int i = 0; i < all.Count; i++) table.AddRow(Cells(all[i], i == rows.Count));
                table.Caption = new TableTitle(units);
                return table;
            }
            table.AddColumn("metric");
            var legend = new StringBuilder();
            for (int i = 0; i < all.Count; i++)
            {
                bool isAll = i == rows.Count;
                table.AddColumn(new TableColumn(isAll ? "[bold]all[/]" : "#" + (i + 1)).RightAligned());
                if (!isAll) legend.Append(i == 0 ? "" : ", ").Append('#').Append(i + 1).Append(' ').Append(all[i].Name);
            }
            var cells = new string[all.Count][];
            for (int i = 0; i < all.Count; i++) cells[i] = Cells(all[i], false);
            for (int m = 0; m < Headers.Length; m++)
            {
                var row = new string[all.Count + 1];
                row[0] = Headers[m];
                for (int i = 0; i < all.Count; i++) row[i + 1] = cells[i][m + 1];
                table.AddRow(row);
            }
            table.Caption = new TableTitle(Markup.Escape(legend.ToString()) + "\n" + units);
            return table;
        }

        static string[] Cells(Row r, bool bold)
        {
            MetricResults m = r.Metrics;
            string name = Markup.Escape(r.Name);
            var cells = new[]
            {
                bold ? "[bold]" + name + "[/]" : name,
                m.frames.ToString(CultureInfo.InvariantCulture),
                F(m.mpjpe), F(m.upe), F(m.lpe), F(m.hpe), F(m.rpe), F1(m.mpjve), F1(m.jitter), F(m.skate), F(m.ground),
                m.maskedHandTerms > 0 ? F(m.hpeMasked) : "-",
            };
            return cells;
        }

        public static string Json(IReadOnlyList<Row> rows, Row overall, string model, int steps, string masking, ulong seed,
            float footPlant, float legSoftness, IReadOnlyList<(string file, string reason)> failed = null)
        {
            using var stream = new MemoryStream();
            using (var w = new Utf8JsonWriter(stream, new JsonWriterOptions { Indented = true }))
            {
                w.WriteStartObject();
                w.WriteString("model", model);
                w.WriteNumber("steps", steps);
                w.WriteString("masking", masking);
                w.WriteNumber("seed", seed);
                w.WriteNumber("foot_plant", footPlant);
                w.WriteNumber("leg_softness", legSoftness);
                w.WritePropertyName("sessions");
                w.WriteStartArray();
                foreach (Row r in rows) WriteRow(w, r);
                w.WriteEndArray();
                w.WritePropertyName("overall");
                WriteRow(w, overall);
                w.WritePropertyName("failed");
                w.WriteStartArray();
                if (failed != null)
                    foreach ((string file, string reason) in failed)
                    {
                        w.WriteStartObject();
                        w.WriteString("file", file);
                        w.WriteString("reason", reason);
                        w.WriteEndObject();
                    }
                w.WriteEndArray();
                w.WriteEndObject();
            }
            return Encoding.UTF8.GetString(stream.ToArray());
        }

        static void WriteRow(Utf8JsonWriter w, Row r)
        {
            MetricResults m = r.Metrics;
            w.WriteStartObject();
            w.WriteString("name", r.Name);
            w.WriteNumber("frames", m.frames);
            w.WriteNumber("mpjpe_cm", m.mpjpe);
            w.WriteNumber("upe_cm", m.upe);
            w.WriteNumber("lpe_cm", m.lpe);
            w.WriteNumber("hpe_cm", m.hpe);
            w.WriteNumber("rpe_cm", m.rpe);
            w.WriteNumber("mpjve_cm_s", m.mpjve);
            w.WriteNumber("jitter_1e2_m_s3", m.jitter);
            w.WriteNumber("skate_cm", m.skate);
            w.WriteNumber("ground_cm", m.ground);
            w.WriteNumber("penetration_cm", m.penetration);
            w.WriteNumber("floating_cm", m.floating);
            if (m.maskedHandTerms > 0) w.WriteNumber("hpe_masked_cm", m.hpeMasked);
            else w.WriteNull("hpe_masked_cm");
            w.WriteNumber("skipped_frames", m.skippedFrames);
            TrackerCounters c = r.Counters;
            w.WriteStartObject("tracker");
            w.WriteNumber("ticks", c.ticks);
            w.WriteNumber("held_ticks", c.heldTicks);
            w.WriteNumber("teleports", c.teleports);
            w.WriteNumber("dropped_non_finite", c.droppedNonFinite);
            w.WriteNumber("dropped_out_of_order", c.droppedOutOfOrder);
            w.WriteNumber("dropped_out_of_range", c.droppedOutOfRange);
            w.WriteNumber("dropped_ahead", c.droppedAhead);
            w.WriteNumber("zero_rotations", c.zeroRotations);
            w.WriteEndObject();
            w.WriteEndObject();
        }

        public static TrackerCounters Sum(TrackerCounters a, TrackerCounters b) => new TrackerCounters
        {
            ticks = a.ticks + b.ticks,
            acceptedSamples = a.acceptedSamples + b.acceptedSamples,
            droppedNonFinite = a.droppedNonFinite + b.droppedNonFinite,
            droppedOutOfOrder = a.droppedOutOfOrder + b.droppedOutOfOrder,
            droppedOutOfRange = a.droppedOutOfRange + b.droppedOutOfRange,
            droppedAhead = a.droppedAhead + b.droppedAhead,
            zeroRotations = a.zeroRotations + b.zeroRotations,
            teleports = a.teleports + b.teleports,
            heldTicks = a.heldTicks + b.heldTicks,
            skippedTicks = a.skippedTicks + b.skippedTicks,
        };
    }
}
