#!/usr/bin/env bash
# Unpacks the shared motion capture (../shared/mocap, see its README) into the ignored folder data/mocap, once.
# The data pipeline's tests read real BVH files from there; the datasets are never committed.
#   bash Tools~/unpack_mocap.sh [SHARED_DIR]     (default: the shared/ folder beside the package root)
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SHARED="${1:-${EGOMDM_SHARED:-$ROOT/../shared}}"
MOCAP="$SHARED/mocap"
DEST="$ROOT/data/mocap"
if [ ! -d "$MOCAP" ]; then
  echo "unpack_mocap: no $MOCAP; the BVH tests need the mocap archives (set EGOMDM_SHARED)" >&2
  exit 1
fi
unpack() { # archive, destination, a file that exists once unpacked
  if [ -e "$2/$3" ]; then return; fi
  mkdir -p "$2"
  echo "unpack_mocap: $1 -> $2"
  tar xJf "$MOCAP/$1" -C "$2"
}
unpack bandai-namco-ds2-train.tar.xz "$DEST/bandai" data/dataset-2_walk_normal_001.bvh
unpack cmu-dance-martial.tar.xz "$DEST/cmu" train_data_bvh/standard.bvh
