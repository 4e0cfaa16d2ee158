#!/bin/bash
# The stirred tank (showCases/stirredTank, the paper's Case 3) with contact on, at a coarse grid (not CI):
# the spin-up runs once, without rags, to the end (the run without rags, the reference for Np and Fl); the
# paper's two rag materials (Table 4: Sim 1 phi 100 N/m, zeta 1e-6 N m; Sim 2 phi 1 N/m, zeta 1e-8 N m; both
# drho 10 kg/m^2) and the neutrally buoyant Sim 3 (drho 0) continue from its last checkpoint before the rags
# enter after the paper's 12.5 revolutions (5 s). Reported: the power and flow numbers over the revolutions
# with the rags (numerics.settledFrom), the rags' strain, points' spacing and folding, the contact
# diagnostics (penetrations, smallest gaps) and the contact stage's cost: per structure point and per step,
# and its share of the step, with the rags where the paper puts them (below the impeller) and, in two short
# runs from rest, placed near the impeller's blades and far from them.
#
#   benchmarks/stirredTankContact.sh [build-dir] [out-dir]          (NP=2 ranks by default)
#   RESOLUTION=24 INSERT=5 END=7 benchmarks/stirredTankContact.sh build results/stirredTankContact
#
# Each run checkpoints every 2000 steps (checkpoint.every): a stopped run continues with
# checkpoint.restart=latest in its folder. Prints one line per run and writes <out-dir>/results.md, the table
# in docs/validation.md (the stirred tank).
set -euo pipefail
build=${1:-build}
out=${2:-results/stirredTankContact}
np=${NP:-2}
resolution=${RESOLUTION:-24}
insert=${INSERT:-5}
end=${END:-7}
here=$(cd "$(dirname "$0")/.." && pwd)
source "$here/benchmarks/benchmarkRun.sh"
benchmark_showCase stirredTank
settled=$(/usr/bin/python3 -c "print(($insert + 0.2 * ($end - $insert)) / $end)")  # skip the first 20 % after the entry
common=(numerics.resolution="$resolution" numerics.endTime="$end" numerics.settledFrom="$settled"
        rags.insertTime="$insert" checkpoint.every=2000 output.probeEvery=0.01)
# The spin-up, which is also the run without rags: every checkpoint kept, for the material runs to start from.
benchmark_run noRags rags.insertTime=100 checkpoint.keep=1000
spinUp=$(/usr/bin/python3 - "$out/noRags" "$insert" <<'PY'
import json, pathlib, sys
run, insert = pathlib.Path(sys.argv[1]), float(sys.argv[2])
dt = json.loads((run / "summary.json").read_text())["units"]["dt"]
before = [d for d in sorted((run / "checkpoints").glob("step_*")) if int(d.name[5:]) * dt < insert - 1e-9]
print(before[-1] if before else "")
PY
)
[ -n "$spinUp" ] || { echo "no spin-up checkpoint before t = $insert in $out/noRags/checkpoints" >&2; exit 1; }
continueFrom() {  # name, keys...: the material run from the spin-up's checkpoint
  local name=$1
  shift
  if [ ! -d "$out/$name/checkpoints" ]; then
    mkdir -p "$out/$name/checkpoints" && cp -r "$spinUp" "$out/$name/checkpoints/"
    echo "$(basename "$spinUp")" >"$out/$name/checkpoints/latest"
  fi
  benchmark_run "$name" "$@"
}
continueFrom sim1
# Sim 2's sheet stretches to several times its length (T-strain about 6) and its edges fold to nothing: with the
# default 2 points per cell its points pass one lattice spacing apart 0.09 s after the entry (the blow-up watch
# stops it, run sim2Default); with 4 points per cell they stay within 0.6 dx, and the strain watch is raised
# to 10 for it.
continueFrom sim2 rag1.tension=1 rag1.bending=1e-8 rag2.tension=1 rag2.bending=1e-8 rag1.pointsPerCell=4 \
  rag2.pointsPerCell=4 watch.maxStrain=10
continueFrom sim2Default rag1.tension=1 rag1.bending=1e-8 rag2.tension=1 rag2.bending=1e-8
continueFrom sim3 rag1.density=0 rag2.density=0
# The contact stage's cost with the rags beside the blades' tips and far below them, over 0.4 s after the entry.
short=(rags.insertTime=0.5 numerics.endTime=0.9 checkpoint.every=0)
benchmark_run nearBlades "${short[@]}" rag1.centre=0.05,0.05,0.145 rag2.centre=-0.05,-0.05,0.145
benchmark_run farFromBlades "${short[@]}" rag1.centre=0.06,0.06,0.03 rag2.centre=-0.06,-0.06,0.03
/usr/bin/python3 "$here/benchmarks/stirred_tank_contact_report.py" "$out" | tee "$out/results.md"
