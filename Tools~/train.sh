#!/usr/bin/env bash
# Trains one of the package's two models from the shared mocap, start to finish, and exports it where it lives:
#
#   bash Tools~/train.sh validation [TRAIN_ARGS...]   # egomdm-v7: default.json on dataset-v2 (held-out styles unseen)
#                                                     #   -> out/models/egomdm-v7 (goldens untouched; the committed
#                                                     #   Training~/models/egomdm-v7 stays the reference its card measures)
#   bash Tools~/train.sh release [TRAIN_ARGS...]      # egomdm-release: release.json on the release cache
#                                                     #   -> Runtime/Models, with the golden vectors (Tests/Golden)
#
# Each step is skipped when its output exists (the unpacked mocap, the dataset cache), so a stopped run goes on with
# `bash Tools~/train.sh release --resume`. TRAIN_ARGS go to egomdm_train.train (--resume, --minutes, --device cuda).
# About 6 minutes for a cache and 55-65 minutes of training alone on a 2-core VM, one torch thread.
# Compare: bash Tools~/model_figures.sh Training~/models/egomdm-v7 out/models/egomdm-v7
# After a release export, regenerate the headless parity golden (Documentation~/unity-runtime.md):
#   EGOMDM_WRITE_GOLDEN=1 dotnet test DotNet~/EgoMDM.Runtime.Tests --filter HeadlessPoseGolden
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
which="${1:-}"
shift $(( $# > 0 ? 1 : 0 ))
case "$which" in
  validation) config=default.json; name=egomdm-v7; cache=dataset-v2.npz; build_flags=(); out=out/models/egomdm-v7; export_flags=(--no-golden) ;;
  release) config=release.json; name=egomdm-release; cache=dataset-release.npz; build_flags=(--train-heldout); out=Runtime/Models; export_flags=() ;;
  *) echo "usage: bash Tools~/train.sh validation|release [TRAIN_ARGS...]" >&2; exit 2 ;;
esac
source Tools~/figures_common.sh
ensure_cache "$cache" "${build_flags[@]}"
"$py" -m egomdm_train.train --config "Training~/configs/$config" --name "$name" "$@"
"$py" -m egomdm_train.export --run "Training~/runs/$name" --out "$out" "${export_flags[@]}"
