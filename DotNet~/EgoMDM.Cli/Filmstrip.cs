using System;
using System.Collections.Generic;
using System.IO;
using EgoMDM.Core;
using SkiaSharp;

namespace EgoMDM.Cli
{
    /// <summary>
    /// A PNG contact sheet of a reconstruction: columns are moments of the session, the top row the ground truth
    /// (when the session has one), the bottom row the prediction with the three devices marked, both seen from
    /// the front of the user's starting heading so a lean or a step reads the same in both rows.
    /// </summary>
    public static class Filmstrip
    {
        const int Panel = 220, Margin = 24, Label = 22;
        static readonly SKColor Background = new SKColor(250, 250, 247);
        static readonly SKColor TruthColor = new SKColor(70, 110, 170);
        static readonly SKColor PredColor = new SKColor(220, 100, 40);
        static readonly SKColor DeviceColor = new SKColor(30, 160, 90);
        static readonly SKColor MaskedColor = new SKColor(180, 180, 180);

        /// <param name="predicted">22 global joint positions per frame</param>
        /// <param name="truth">22 per frame, or null</param>
        /// <param name="devices">3 world device positions per frame (head, left, right), with tracked flags</param>
        public static void Write(string path, string title, IReadOnlyList<Vec3[]> predicted, IReadOnlyList<Vec3[]> truth,
            IReadOnlyList<Vec3[]> devices, IReadOnlyList<bool[]> tracked, Quat viewHeading, int columns = 8)
        {
            int frames = predicted.Count;
            if (frames == 0) throw new ArgumentException("nothing to draw");
            columns = Math.Max(1, Math.Min(columns, frames));
            int rows = truth != null ? 2 : 1;
            int width = Margin * 2 + columns * Panel;
            int height = Margin * 2 + Label + rows * (Panel + Label);
            using var bitmap = new SKBitmap(width, height);
            using var canvas = new SKCanvas(bitmap);
            canvas.Clear(Background);
            using var font = new SKFont(SKTypeface.Default, 14f);
            using var text = new SKPaint { Color = SKColors.Black, IsAntialias = true };
            canvas.DrawText(title, Margin, Margin + 12, SKTextAlign.Left, font, text);

            Quat toView = Quat.Inverse(viewHeading);
            for (int c = 0; c < columns; c++)
            {
                int f = columns == 1 ? 0 : (int)Math.Round(c * (frames - 1) / (double)(columns - 1));
                float x0 = Margin + c * Panel;
                float y = Margin + Label;
                Vec3 centre = predicted[f][0];
                if (truth != null)
                {
                    DrawLabel(canvas, font, text, $"truth  f{f}", x0, y + 14);
                    DrawSkeleton(canvas, truth[f], truth[f][0], toView, x0, y + Label, TruthColor);
                    y += Panel + Label;
                }
                DrawLabel(canvas, font, text, $"EgoMDM  f{f}", x0, y + 14);
                DrawSkeleton(canvas, predicted[f], centre, toView, x0, y + Label, PredColor);
                if (devices != null)
                    for (int d = 0; d < 3; d++)
                        DrawPoint(canvas, devices[f][d], centre, toView, x0, y + Label,
                            tracked == null || tracked[f][d] ? DeviceColor : MaskedColor, 5f);
            }
            Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(path)));
            using var image = SKImage.FromBitmap(bitmap);
            using var data = image.Encode(SKEncodedImageFormat.Png, 100);
            // Whole or not at all: a killed run leaves the previous PNG, not a truncated one.
            using AtomicFile file = AtomicFile.Create(path);
            data.SaveTo(file.Stream);
            file.Commit();
        }

        static void DrawLabel(SKCanvas canvas, SKFont font, SKPaint paint, string s, float x, float y) =>
            canvas.DrawText(s, x + 6, y, SKTextAlign.Left, font, paint);

        // Front view: x right, y up, 1 px = Scale m, the pelvis centred horizontally and the floor near the bottom.
        const float Scale = Panel / 2.3f;

        static SKPoint Project(Vec3 p, Vec3 centre, Quat toView, float x0, float y0)
        {
            Vec3 v = toView * new Vec3(p.x - centre.x, p.y, p.z - centre.z);
            return new SKPoint(x0 + Panel * 0.5f + v.x * Scale, y0 + Panel - 10f - v.y * Scale);
        }

        static void DrawSkeleton(SKCanvas canvas, Vec3[] joints, Vec3 centre, Quat toView, float x0, float y0, SKColor color)
        {
            using var bone = new SKPaint { Color = color, StrokeWidth = 3f, IsAntialias = true, StrokeCap = SKStrokeCap.Round };
            using var floor = new SKPaint { Color = new SKColor(200, 200, 200), StrokeWidth = 1f };
            canvas.DrawLine(x0 + 10, y0 + Panel - 10f, x0 + Panel - 10, y0 + Panel - 10f, floor);
            for (int j = 1; j < Skeleton.JointCount; j++)
            {
                if (!joints[j].IsFinite || !joints[Skeleton.Parent(j)].IsFinite) continue;
                canvas.DrawLine(Project(joints[Skeleton.Parent(j)], centre, toView, x0, y0),
                    Project(joints[j], centre, toView, x0, y0), bone);
            }
            DrawPoint(canvas, joints[(int)Joint.Head], centre, toView, x0, y0, color, 6f);
        }

        static void DrawPoint(SKCanvas canvas, Vec3 p, Vec3 centre, Quat toView, float x0, float y0, SKColor color, float radius)
        {
            if (!p.IsFinite) return;
            using var paint = new SKPaint { Color = color, IsAntialias = true };
            canvas.DrawCircle(Project(p, centre, toView, x0, y0), radius, paint);
        }
    }
}
