#!/usr/bin/env bash
# A model's figures on the fixed evaluation splits, with the package's own evaluator (egomdm eval, ONNX Runtime,
# the runtime's BodyTracker): the held-out split (Bandai elderly/youthful, CMU martial: 661 clips) and the
# random-val split (116 clips of the training styles), K = 5, no masking, on the dataset cache's own devices.
#
#   bash Tools~/model_figures.sh [MODEL_DIR ...]      (default: Runtime/Models, the bundled release model)
#   bash Tools~/model_figures.sh Training~/models/egomdm-v7 Runtime/Models    # validation and release model
#
# Needs the shared mocap beside the package (Tools~/unpack_mocap.sh). The first run builds the dataset cache
# (Training~/cache/dataset-v2.npz, about 5 minutes) and writes the two splits as sessions under
# Training~/cache/sessions; later runs reuse them. Per model and split, the JSON report goes to
# out/figures/<model folder name>-<split>.json and the summary line to stdout.
# The release model trained on the held-out clips, so its held-out figures are not held-out figures
# (Runtime/Models/MODEL_CARD.md); random-val is unseen by both models.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
models=("$@")
[ ${#models[@]} -gt 0 ] || models=(Runtime/Models)
source Tools~/figures_common.sh
out=out/figures
ensure_split_sessions
mkdir -p "$out"
build_cli
for model in "${models[@]}"; do
  name="$(basename "$model")"
  for split in heldout random-val; do
    report="$out/$name-$split.json"
    cli eval "$sessions/$split" --model "$model" --json >"$report" 2>/dev/null
    "$py" - "$report" "$model" "$split" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
a = r["overall"]
g = a.get("ground_truth") or {}
keys = (("MPJPE", "mpjpe_cm"), ("UPE", "upe_cm"), ("LPE", "lpe_cm"), ("HPE", "hpe_cm"), ("RPE", "rpe_cm"),
        ("MPJVE", "mpjve_cm_s"), ("Jitter", "jitter_1e2_m_s3"), ("Skate", "skate_cm"), ("Ground", "ground_cm"))
print(f"{sys.argv[2]}, {sys.argv[3]}: {len(r['sessions'])} sessions, {a['frames']} frames, K {r['steps']}: " +
      ", ".join(f"{n} {a[k]:.3f}" for n, k in keys) +
      "; ground truth Jitter {:.3f}, Skate {:.3f}, Ground {:.3f}".format(
          g.get("jitter_1e2_m_s3", float("nan")), g.get("skate_cm", float("nan")), g.get("ground_cm", float("nan"))))
EOF
  done
done
