# Sourced by Tools~/train.sh, model_figures.sh and grip_table.sh (not run on its own): the shared steps that
# prepare the data a model is trained or measured on. Each step is skipped when its output exists.
# Expects: set -euo pipefail, and the working directory at the repository root.
py=/usr/bin/python3
export PYTHONPATH="$PWD/Training~" OMP_NUM_THREADS=1
sessions=Training~/cache/sessions

# ensure_cache FILE [BUILD_FLAGS...]: the dataset cache Training~/cache/FILE, from the unpacked shared mocap.
ensure_cache() {
  local file="$1"; shift
  bash Tools~/unpack_mocap.sh
  if [ ! -f "Training~/cache/$file" ]; then
    mkdir -p Training~/cache
    "$py" -m egomdm_train.dataset build --out "Training~/cache/$file" --variants 3 "$@"
  fi
}

# ensure_split_sessions: the held-out and random-val splits of dataset-v2 written as sessions under $sessions.
ensure_split_sessions() {
  ensure_cache dataset-v2.npz
  local split
  for split in heldout random-val; do
    if [ ! -f "$sessions/$split/.complete" ]; then
      rm -rf "$sessions/$split"
      "$py" -m egomdm_train.make_sessions --data Training~/cache/dataset-v2.npz --split "$split" \
        --out "$sessions/$split" >/dev/null
      touch "$sessions/$split/.complete"
    fi
  done
}

# cli ARGS...: the egomdm CLI, built once in Release by build_cli.
build_cli() { dotnet build -c Release DotNet~/EgoMDM.Cli -v q -nologo >/dev/null; }
cli() { dotnet run -c Release --no-build --project DotNet~/EgoMDM.Cli -- "$@"; }
