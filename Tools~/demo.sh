#!/usr/bin/env bash
# Runs the headless demo on a fresh machine: the bundled sample sessions through the bundled model, printing the
# metrics table and writing BVH files and PNG filmstrips to out/demo (or the folder given as $1).
# Needs only the .NET 10 SDK; NuGet restores ONNX Runtime, SkiaSharp and Spectre.Console on the first run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-out/demo}"
cd "$root"
if ! command -v dotnet >/dev/null 2>&1; then
  echo "demo.sh: the .NET SDK (10.0) is required: https://dot.net (or apt-get install dotnet-sdk-10.0)" >&2
  exit 1
fi
shift $(( $# > 0 ? 1 : 0 ))
exec dotnet run -c Release --project DotNet~/EgoMDM.Cli -- demo --out "$out" "$@"
