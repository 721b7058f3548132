#!/usr/bin/env bash
# Runs every test runner of the package and ends with one line "N passed, N failed" summed over all of them;
# exits non-zero when a test failed or a runner could not run (build error, crash, no tests where tests exist).
# pytest runs twice: as is, and with numpy's AVX/FMA dispatch switched off (another SIMD code path, as on CPUs
# with other extensions); each pass counts as a runner of its own.
#   bash Tools~/test.sh              everything
#   bash Tools~/test.sh --dotnet     only dotnet test          bash Tools~/test.sh --python   only pytest
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
RESULTS="$ROOT/out/test-results"
PYTHON="${PYTHON:-/usr/bin/python3}"
[ -x "$PYTHON" ] || PYTHON="$(command -v python3)"

run_dotnet=1; run_python=1
case "${1:-}" in
  --dotnet) run_python=0 ;;
  --python) run_dotnet=0 ;;
  "") ;;
  *) echo "usage: bash Tools~/test.sh [--dotnet|--python]" >&2; exit 2 ;;
esac

passed=0; failed=0; skipped=0; runner_errors=0

# One pytest run as a runner of its own: adds its counts, flags a run that failed without a failing test.
run_pytest() { # label, results folder
  local label="$1" dir="$2" rc p f sk
  echo "== $label: $PYTHON -m pytest -q Training~/tests"
  rm -rf "$dir"; mkdir -p "$dir"
  "$PYTHON" -m pytest -q -p no:cacheprovider Training~/tests --junitxml="$dir/junit.xml"
  rc=$?
  read -r p f sk < <("$PYTHON" - "$dir/junit.xml" <<'PY'
import os, sys, xml.etree.ElementTree as ET
p = f = skip = 0
if os.path.exists(sys.argv[1]):
    for s in ET.parse(sys.argv[1]).getroot().iter("testsuite"):
        t, fl, e, sk = (int(s.get(k, 0)) for k in ("tests", "failures", "errors", "skipped"))
        p += t - fl - e - sk
        f += fl + e
        skip += sk
print(p, f, skip)
PY
)
  passed=$((passed + ${p:-0})); failed=$((failed + ${f:-0})); skipped=$((skipped + ${sk:-0}))
  echo "$label: ${p:-0} passed, ${f:-0} failed (exit $rc)"
  if [ "$rc" -eq 5 ]; then
    echo "error: Training~/tests exists but pytest collected no tests" >&2
    runner_errors=$((runner_errors + 1))
  elif [ "$rc" -ne 0 ] && [ "${f:-0}" -eq 0 ]; then
    echo "error: pytest exited $rc without a failing test (collection or usage error)" >&2
    runner_errors=$((runner_errors + 1))
  fi
}

if [ "$run_dotnet" = 1 ]; then
  echo "== dotnet test DotNet~/EgoMDM.slnx"
  rm -rf "$RESULTS/dotnet"; mkdir -p "$RESULTS/dotnet"
  if ! command -v dotnet >/dev/null; then
    echo "error: dotnet not found; install the .NET SDK (10)" >&2
    runner_errors=$((runner_errors + 1))
  else
    # The stub fidelity and dependency checks read the Unity packages' sources (the tests unpack them too if needed).
    bash "Tools~/unpack_unity_packages.sh" || echo "warning: Unity package sources not unpacked; EgoMDM.Package.Tests will fail" >&2
    dotnet test DotNet~/EgoMDM.slnx --nologo --logger "trx" --results-directory "$RESULTS/dotnet" \
      2>&1 | tee "$RESULTS/dotnet/console.log"
    rc=${PIPESTATUS[0]}
    # dotnet test prints one summary line per test project ("Passed!  - Failed: 0, Passed: 47, Skipped: 2, ...").
    read -r p f sk < <("$PYTHON" - "$RESULTS/dotnet/console.log" <<'PY'
import re, sys
p = f = skip = 0
for line in open(sys.argv[1], encoding="utf-8", errors="replace"):
    m = re.search(r"(?:Passed|Failed)!\s+-\s+Failed:\s+(\d+),\s+Passed:\s+(\d+),\s+Skipped:\s+(\d+)", line)
    if m:
        f += int(m.group(1)); p += int(m.group(2)); skip += int(m.group(3))
print(p, f, skip)
PY
)
    passed=$((passed + ${p:-0})); failed=$((failed + ${f:-0})); skipped=$((skipped + ${sk:-0}))
    echo "dotnet: ${p:-0} passed, ${f:-0} failed (exit $rc)"
    if [ "$rc" -ne 0 ] && [ "${f:-0}" -eq 0 ]; then
      echo "error: dotnet test exited $rc without a failing test (build error or crashed test host)" >&2
      runner_errors=$((runner_errors + 1))
    fi
  fi
fi

if [ "$run_python" = 1 ] && [ -d "Training~/tests" ]; then
  # The data pipeline's tests read real BVH files: unpack the shared mocap into the ignored data/ once.
  bash "Tools~/unpack_mocap.sh" || echo "warning: mocap not unpacked; the BVH tests will be skipped (and counted)" >&2
  run_pytest "pytest" "$RESULTS/pytest"
  # Second pass with numpy's SIMD dispatch limited to SSE: numpy's vectorised maths takes another code path on
  # CPUs with AVX2 or AVX-512, and a test that holds on one path only would fail on another machine. Only the
  # features this numpy dispatches and this CPU has are named (numpy 1.24 warns, 2.x refuses to import on others).
  simd="$("$PYTHON" -c 'from numpy.core._multiarray_umath import __cpu_dispatch__ as d, __cpu_features__ as f
print(" ".join(n for n in d if f.get(n) and n.startswith(("AVX", "FMA", "F16C"))))' 2>/dev/null)"
  if [ -n "$simd" ]; then
    NPY_DISABLE_CPU_FEATURES="$simd" run_pytest "pytest (numpy without $simd)" "$RESULTS/pytest-no-simd"
  else
    echo "== second pytest pass skipped: this numpy dispatches no AVX/FMA code on this CPU"
  fi
fi

[ "$runner_errors" -gt 0 ] && echo "$runner_errors runner error(s): see above" >&2
if [ "$skipped" -gt 0 ]; then echo "$passed passed, $failed failed, $skipped skipped"; else echo "$passed passed, $failed failed"; fi
if [ "$failed" -gt 0 ] || [ "$runner_errors" -gt 0 ]; then exit 1; fi
exit 0
