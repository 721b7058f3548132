#!/usr/bin/env bash
# Unpacks the shared Unity package sources (../shared/unity-packages/*.tar.xz, see its README) into the ignored
# folder .cache/unity-packages/<package>@<version>/, once per archive. EgoMDM.Package.Tests reads them: the stub
# fidelity index (Roslyn over the packages' sources) and the dependency check (their package.json files).
#   bash Tools~/unpack_unity_packages.sh [SHARED_DIR]     (default: $EGOMDM_SHARED, else shared/ beside the root)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SHARED="${1:-${EGOMDM_SHARED:-$ROOT/../shared}}"
SRC="$SHARED/unity-packages"
DEST="$ROOT/.cache/unity-packages"
if [ ! -d "$SRC" ]; then
  echo "unpack_unity_packages: no $SRC; the stub and dependency checks need it (set EGOMDM_SHARED)" >&2
  exit 1
fi
mkdir -p "$DEST"
count=0
for archive in "$SRC"/*.tar.xz; do
  [ -e "$archive" ] || continue
  name="$(basename "$archive" .tar.xz)"
  count=$((count + 1))
  # The stamp is written last, so an interrupted unpack is redone rather than half-used.
  if [ -e "$DEST/$name/.unpacked" ] && [ "$DEST/$name/.unpacked" -nt "$archive" ]; then continue; fi
  rm -rf "${DEST:?}/$name"
  echo "unpack_unity_packages: $name"
  tar xJf "$archive" -C "$DEST"
  [ -d "$DEST/$name" ] || { echo "unpack_unity_packages: $archive did not hold $name/" >&2; exit 1; }
  touch "$DEST/$name/.unpacked"
done
[ "$count" -gt 0 ] || { echo "unpack_unity_packages: no archives in $SRC" >&2; exit 1; }
