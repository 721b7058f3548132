#!/usr/bin/env bash
# What a displaced and turned grip costs each model: sessions copied with every controller sample moved along
# the hand by 0, 3 and 6 cm and turned about the palm normal by 0, 15 and 30 degrees (egomdm grip), each copy
# reconstructed by each model (egomdm eval, K = 5, no masking), printed as one markdown table.
#
#   bash Tools~/grip_table.sh [MODEL_DIR ...]   (default: Training~/models/egomdm-v7 Runtime/Models)
#
# Two session sets, both written once under Training~/cache/sessions:
# - random-val: the random-val split of the dataset cache (116 clips of the training styles), unseen by every
#   model here (the release cache keeps the same random-val clips out of training);
# - grip24: the 24 sessions of Documentation~/controllers.md (the 10 Bandai actions in elderly and youthful,
#   take 002, and CMU martial 03, 05, 06, 08; first 10 s), held out from the validation model only.
# Needs the shared mocap beside the package; shares the cache and split sessions of model_figures.sh
# (Tools~/figures_common.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
models=("$@")
[ ${#models[@]} -gt 0 ] || models=(Training~/models/egomdm-v7 Runtime/Models)
source Tools~/figures_common.sh
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
ensure_split_sessions
if [ ! -f "$sessions/grip24/.complete" ]; then
  rm -rf "$sessions/grip24"
  bvh=()
  for action in raise-up-both-hands raise-up-left-hand raise-up-right-hand run walk walk-turn-left walk-turn-right \
                wave-both-hands wave-left-hand wave-right-hand; do
    for style in elderly youthful; do bvh+=("data/mocap/bandai/data/dataset-2_${action}_${style}_002.bvh"); done
  done
  for take in 03 05 06 08; do bvh+=("data/mocap/cmu/train_data_bvh/martial/$take.bvh"); done
  "$py" -m egomdm_train.make_sessions --bvh "${bvh[@]}" --max-seconds 10 --out "$sessions/grip24" >/dev/null
  touch "$sessions/grip24/.complete"
fi
build_cli
results="$scratch/results.tsv"
for set in random-val grip24; do
  for cm in 0 3 6; do
    for deg in 0 15 30; do
      copy="$scratch/$set-$cm-$deg"
      cli grip "$sessions/$set" --out "$copy" --offset=-$cm,0,0 --turn "$deg" >/dev/null 2>&1
      for model in "${models[@]}"; do
        cli eval "$copy" --model "$model" --json 2>/dev/null >"$scratch/report.json"
        "$py" -c 'import json,sys; a=json.load(open(sys.argv[1]))["overall"]; print("\t".join(sys.argv[2:]+[f"{a[k]:.2f}" for k in ("mpjpe_cm","upe_cm","lpe_cm","hpe_cm")]))' \
          "$scratch/report.json" "$set" "$cm" "$deg" "$model" >>"$results"
      done
      rm -rf "$copy"
    done
  done
done
mkdir -p out/figures
{ printf 'set\tdisplaced_cm\tturned_deg\tmodel\tmpjpe\tupe\tlpe\thpe\n'; cat "$results"; } >out/figures/grip.tsv
"$py" - "$results" "${models[@]}" <<'EOF'
import sys
rows = [l.rstrip("\n").split("\t") for l in open(sys.argv[1])]
models = sys.argv[2:]
for s in ("random-val", "grip24"):
    print(f"\n{s}: MPJPE / UPE / HPE (cm) per model (LPE too in out/figures/grip.tsv)\n")
    print("| displaced (cm) | turned (deg) | " + " | ".join(models) + " |")
    print("|---|---|" + "---|" * len(models))
    for cm in ("0", "3", "6"):
        for deg in ("0", "15", "30"):
            cells = {r[3]: r for r in rows if r[:3] == [s, cm, deg]}
            print(f"| {cm} | {deg} | " + " | ".join(f"{cells[m][4]} / {cells[m][5]} / {cells[m][7]}" for m in models) + " |")
EOF
