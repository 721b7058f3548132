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
            /// <summary>The ground truth's own figures over the same frames (<see cref="MetricAccumulator.GroundTruthResult"/>);
            /// frames 0 when not measured.</summary>
            public MetricResults GroundTruth;
            public TrackerCounters Counters;
        }

        /// <summary>The name of the table row that shows the ground truth's own Jitter, Skate and Ground.</summary>
        public const string GroundTruthRowName = "ground truth";

        static string F(double v) => v.ToString("0.00", CultureInfo.InvariantCulture);
        static string F1(double v) => v.ToString("0.0", CultureInfo.InvariantCulture);

        static readonly string[] Headers = { "frames", "MPJPE", "UPE", "LPE", "HPE", "RPE", "MPJVE", "Jitter", "Skate", "Ground", "HPE-masked" };
        /// <summary>Below this console width the table is turned (metrics as rows, sessions as numbered columns).</summary>
        public const int WideLayoutWidth = 130;

        public static Table Table(IReadOnlyList<Row> rows, Row overall, string caption, int consoleWidth = 160)
        {
            var all = new List<Row>(rows);
            if (overall != null && rows.Count > 1) all.Add(overall);
            Row reference = overall ?? (rows.Count > 0 ? rows[rows.Count - 1] : null);
            var table = new Table().Border(TableBorder.Rounded);
            table.Title = new TableTitle(caption);
            string units = "cm; MPJVE cm/s; Jitter 10^2 m/s^3; no alignment; 60 fps";
            if (consoleWidth >= WideLayoutWidth)
            {
                table.AddColumn("session");
                foreach (string h in Headers) table.AddColumn(new TableColumn(h).RightAligned());
                for (int i = 0; i < all.Count; i++) table.AddRow(Cells(all[i], i == rows.Count));
                if (reference != null && reference.GroundTruth.frames > 0) table.AddRow(GroundTruthCells(reference.GroundTruth));
                table.Caption = new TableTitle(units + GroundTruthNote);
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
            bool withTruth = reference != null && reference.GroundTruth.frames > 0;
            if (withTruth) table.AddColumn(new TableColumn("[italic]truth[/]").RightAligned());
            var cells = new string[all.Count][];
            for (int i = 0; i < all.Count; i++) cells[i] = Cells(all[i], false);
            string[] truth = withTruth ? GroundTruthCells(reference.GroundTruth) : null;
            for (int m = 0; m < Headers.Length; m++)
            {
                var row = new string[all.Count + 1 + (withTruth ? 1 : 0)];
                row[0] = Headers[m];
                for (int i = 0; i < all.Count; i++) row[i + 1] = cells[i][m + 1];
                if (withTruth) row[all.Count + 1] = truth[m + 1];
                table.AddRow(row);
            }
            table.Caption = new TableTitle(Markup.Escape(legend.ToString()) + "\n" + units + (withTruth ? GroundTruthNote : ""));
            return table;
        }

        const string GroundTruthNote = "; ground truth: the motion's own Jitter, Skate and Ground over the same frames";

        /// <summary>The ground truth row: only the metrics a motion has on its own (its errors are 0 by definition).</summary>
        static string[] GroundTruthCells(MetricResults g) => new[]
        {
            "[italic]" + GroundTruthRowName + "[/]", g.frames.ToString(CultureInfo.InvariantCulture),
            "-", "-", "-", "-", "-", "-", F1(g.jitter), F(g.skate), F(g.ground), "-",
        };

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
            float footPlant, float legSoftness, IReadOnlyList<(string file, string reason)> failed = null,
            string filter = "off", double filterLagFrames = double.NaN)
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
                w.WriteString("filter", filter);
                // The latency the output filter adds: the shift (frames at 60 Hz) that best aligns the filtered
                // joints with the unfiltered reconstruction of the same sessions (TrajectoryLag); null when off.
                if (double.IsNaN(filterLagFrames)) w.WriteNull("filter_lag_frames");
                else w.WriteNumber("filter_lag_frames", filterLagFrames);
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
            if (r.GroundTruth.frames > 0)
            {
                MetricResults g = r.GroundTruth;
                w.WriteStartObject("ground_truth");
                w.WriteNumber("frames", g.frames);
                w.WriteNumber("jitter_1e2_m_s3", g.jitter);
                w.WriteNumber("skate_cm", g.skate);
                w.WriteNumber("ground_cm", g.ground);
                w.WriteNumber("penetration_cm", g.penetration);
                w.WriteNumber("floating_cm", g.floating);
                w.WriteEndObject();
            }
            else w.WriteNull("ground_truth");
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
