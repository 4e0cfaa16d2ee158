#!/bin/bash
# The water tunnel (showCases/waterTunnel, the paper's Case 2), 2 s after the release, with contact on (not CI):
#   physical<N>  the physical density difference (rho* 0.03, its weight and its inertia) at N cells per L:
#                24 (the paper's 2 mm grid), 20 (2.4 mm) and 16 (3 mm), the resolution study;
#   trick1, trick10  the paper's trick at the CI's 16 cells per L: the inertia's rho* raised to 1 and 10
#                (rag.inertialMassRatio), the weight kept physical.
# Every run writes vertical mid-plane slices every 0.5 L/U (for the pole's mean jet and the snapshots) and
# checkpoints every 2000 steps: a stopped run continues with checkpoint.restart=latest in its folder.
#
#   benchmarks/waterTunnel.sh [build-dir] [out-dir]          (NP=2 ranks by default; RUNS="physical16 trick1")
#
# Then benchmarks/water_tunnel_report.py <out-dir> writes results.md (the table in docs/validation.md) and the
# PNGs: trick.png (streamwise travel and height against time, physical against raised inertia),
# resolution.png, jet.png (the mean vertical velocity behind the pole), and in the finest physical run's folder
# displacements.png (the DIC-like three components of the tracked points) and slices.png (Figure 5).
set -euo pipefail
build=${1:-build}
out=${2:-results/waterTunnel}
np=${NP:-2}
runs=${RUNS:-physical16 trick1 trick10 physical20 physical24}
here=$(cd "$(dirname "$0")/.." && pwd)
source "$here/benchmarks/benchmarkRun.sh"
benchmark_showCase waterTunnel
slices=$(/usr/bin/python3 -c "print(' '.join(str(0.5 * k) for k in range(2, 42)) + ' 20.75')")
common=(checkpoint.every=2000 output.sliceTimes="$slices")
for name in $runs; do
  case $name in
    physical*) benchmark_run "$name" numerics.resolution="${name#physical}" ;;
    trick*) benchmark_run "$name" numerics.resolution=16 rag.inertialMassRatio="${name#trick}" ;;
    *) echo "unknown run $name" >&2; exit 2 ;;
  esac
done
/usr/bin/python3 "$here/benchmarks/water_tunnel_report.py" "$out" | tee "$out/results.md"
