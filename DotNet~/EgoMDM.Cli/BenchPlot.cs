using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using SkiaSharp;

namespace EgoMDM.Cli
{
    /// <summary>
    /// The PNG of `egomdm bench --avatars-curve`: milliseconds per frame (median wall clock, the p99 dashed, the
    /// thread's CPU time median dotted, which leaves out waits for a core on a loaded machine) against the
    /// number of avatars, one by one and batched, on log-log axes (avatars double from point to point, and the
    /// costs span two orders of magnitude), with the budgets of the many-avatars targets marked.
    /// </summary>
    public static class BenchPlot
    {
        const int Width = 820, Height = 480, Left = 70, Right = 30, Top = 50, Bottom = 60;
        static readonly SKColor Background = new SKColor(250, 250, 247);
        static readonly SKColor OneByOneColor = new SKColor(220, 100, 40);
        static readonly SKColor BatchedColor = new SKColor(70, 110, 170);
        static readonly SKColor GridColor = new SKColor(215, 215, 210);
        static readonly SKColor TargetColor = new SKColor(30, 160, 90);

        /// <summary>Targets (avatars, ms per frame) drawn as marks: 32 avatars in 4 ms, 128 in 16 ms.</summary>
        static readonly (int avatars, double ms)[] Targets = { (32, 4.0), (128, 16.0) };

        public static void Write(string path, IReadOnlyList<(BenchCommand.Result oneByOne, BenchCommand.Result batched)> points, string title)
        {
            if (points.Count == 0) throw new ArgumentException("nothing to plot");
            int maxAvatars = points[points.Count - 1].batched.Avatars;
            double yMin = double.MaxValue, yMax = 0;
            foreach (var (o, b) in points)
                foreach (double v in new[] { o.FrameP50, o.FrameP99, b.FrameP50, b.FrameP99 })
                {
                    yMin = Math.Min(yMin, v);
                    yMax = Math.Max(yMax, v);
                }
            foreach (var t in Targets) if (t.avatars <= maxAvatars) yMax = Math.Max(yMax, t.ms);
            double logMin = Math.Floor(Math.Log10(Math.Max(yMin, 1e-3))), logMax = Math.Ceiling(Math.Log10(Math.Max(yMax, 1e-3) * 1.01));
            if (logMax <= logMin) logMax = logMin + 1;
            double xMax = Math.Max(1, Math.Log2(maxAvatars));
            float X(int avatars) => (float)(Left + (Width - Left - Right) * (Math.Log2(avatars) / xMax));
            float Y(double ms) => (float)(Height - Bottom - (Height - Top - Bottom) * ((Math.Log10(Math.Max(ms, 1e-3)) - logMin) / (logMax - logMin)));

            using var bitmap = new SKBitmap(Width, Height);
            using var canvas = new SKCanvas(bitmap);
            canvas.Clear(Background);
            using var font = new SKFont(SKTypeface.Default, 13f);
            using var text = new SKPaint { Color = SKColors.Black, IsAntialias = true };
            using var grid = new SKPaint { Color = GridColor, StrokeWidth = 1, IsAntialias = true, Style = SKPaintStyle.Stroke };
            canvas.DrawText(title, Left, 28, SKTextAlign.Left, font, text);

            for (double e = logMin; e <= logMax + 1e-9; e++)
                foreach (double m in new[] { 1.0, 2.0, 5.0 })
                {
                    double ms = m * Math.Pow(10, e);
                    if (Math.Log10(ms) > logMax + 1e-9) continue;
                    float y = Y(ms);
                    canvas.DrawLine(Left, y, Width - Right, y, grid);
                    canvas.DrawText(ms.ToString("0.###", CultureInfo.InvariantCulture), Left - 8, y + 4, SKTextAlign.Right, font, text);
                }
            foreach (var (_, b) in points)
            {
                float x = X(b.Avatars);
                canvas.DrawLine(x, Top, x, Height - Bottom, grid);
                canvas.DrawText(b.Avatars.ToString(CultureInfo.InvariantCulture), x, Height - Bottom + 18, SKTextAlign.Center, font, text);
            }
            canvas.DrawText("avatars", (Left + Width - Right) / 2f, Height - 18, SKTextAlign.Center, font, text);
            canvas.Save();
            canvas.RotateDegrees(-90);
            canvas.DrawText("ms per frame", -(Top + Height - Bottom) / 2f, 18, SKTextAlign.Center, font, text);
            canvas.Restore();

            Series(canvas, points, true, p => p.oneByOne.FrameP50, OneByOneColor, false, X, Y);
            Series(canvas, points, false, p => p.oneByOne.FrameP99, OneByOneColor, true, X, Y);
            Series(canvas, points, true, p => p.batched.FrameP50, BatchedColor, false, X, Y);
            Series(canvas, points, false, p => p.batched.FrameP99, BatchedColor, true, X, Y);
            if (!double.IsNaN(points[0].batched.CpuP50))
            {
                Series(canvas, points, false, p => p.oneByOne.CpuP50, OneByOneColor, false, X, Y, dotted: true);
                Series(canvas, points, false, p => p.batched.CpuP50, BatchedColor, false, X, Y, dotted: true);
            }
            using var target = new SKPaint { Color = TargetColor, StrokeWidth = 2, IsAntialias = true, Style = SKPaintStyle.Stroke };
            foreach (var t in Targets)
            {
                if (t.avatars > maxAvatars) continue;
                float x = X(t.avatars), y = Y(t.ms);
                canvas.DrawLine(x - 9, y, x + 9, y, target);
                canvas.DrawLine(x, y - 9, x, y + 9, target);
            }
            Legend(canvas, font, 0, "one by one (median wall clock; p99 dashed; CPU time median dotted)", OneByOneColor);
            Legend(canvas, font, 1, "batched (median wall clock; p99 dashed; CPU time median dotted)", BatchedColor);
            Legend(canvas, font, 2, "target budget", TargetColor);

            string dir = Path.GetDirectoryName(Path.GetFullPath(path));
            if (!string.IsNullOrEmpty(dir)) Directory.CreateDirectory(dir);
            using SKImage image = SKImage.FromBitmap(bitmap);
            using SKData data = image.Encode(SKEncodedImageFormat.Png, 100);
            using FileStream file = File.Create(path);
            data.SaveTo(file);
        }

        static void Series(SKCanvas canvas, IReadOnlyList<(BenchCommand.Result oneByOne, BenchCommand.Result batched)> points, bool dots,
            Func<(BenchCommand.Result oneByOne, BenchCommand.Result batched), double> value, SKColor color, bool dashed,
            Func<int, float> x, Func<double, float> y, bool dotted = false)
        {
            using var line = new SKPaint { Color = color, StrokeWidth = dashed || dotted ? 1.5f : 2.5f, IsAntialias = true, Style = SKPaintStyle.Stroke };
            using SKPathEffect dash = dashed ? SKPathEffect.CreateDash(new[] { 6f, 4f }, 0) : dotted ? SKPathEffect.CreateDash(new[] { 2f, 3f }, 0) : null;
            line.PathEffect = dash;
            using var dot = new SKPaint { Color = color, IsAntialias = true, Style = SKPaintStyle.Fill };
            for (int i = 0; i < points.Count; i++)
            {
                float px = x(points[i].batched.Avatars), py = y(value(points[i]));
                if (i > 0) canvas.DrawLine(x(points[i - 1].batched.Avatars), y(value(points[i - 1])), px, py, line);
                if (dots) canvas.DrawCircle(px, py, 3.5f, dot);
            }
        }

        static void Legend(SKCanvas canvas, SKFont font, int row, string label, SKColor color)
        {
            float x = Left + 16, y = Top + 14 + row * 18;
            using var paint = new SKPaint { Color = color, StrokeWidth = 3, IsAntialias = true };
            canvas.DrawLine(x, y - 4, x + 22, y - 4, paint);
            using var text = new SKPaint { Color = SKColors.Black, IsAntialias = true };
            canvas.DrawText(label, x + 30, y, SKTextAlign.Left, font, text);
        }
    }
}
