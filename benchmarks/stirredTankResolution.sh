#!/bin/bash
# What accuracy costs in the stirred tank (showCases/stirredTank, the paper's Case 3, no rags): the power and
# flow numbers over settled revolutions at several grids, baffled (4 standard baffles, the case the literature
# pins down: Np about 1.3, Fl 0.75-0.8) and unbaffled (the paper's tank: Np 0.5-0.65), each run from rest.
# Reported per run: cells, steps per revolution, Np and Fl (mean and spread over the settled revolutions),
# wall time and core-hours; per case the observed order and the Richardson estimate from the three finest
# grids, and the cost of the paper's 72 cells per D extrapolated from the finest run's cell-update rate.
#
#   benchmarks/stirredTankResolution.sh [build-dir] [out-dir]            (NP=2 ranks by default)
#   BAFFLED="24 30 36 48" RETRACTED="24 36" HAT2="24 36 48" UNBAFFLED="24 36" \
#     benchmarks/stirredTankResolution.sh build results/stirredTankResolution
#
# The baffled runs put the impeller at the standard clearance C = T/3 (the literature's values are for it; at
# the scene's mid-height C/D = 1.2, far above the clearance at which a pitched-blade turbine's discharge turns
# radial), its shaft up to 20 mm below the lid, last 10 revolutions (4 s) and average revolutions 6-10. The
# unbaffled tank is the scene as shipped (mid-height): it co-rotates for longer (its Np still falls at
# revolution 13) and runs 17.5 revolutions (7 s), averaging revolutions 15-17.
# Every run checkpoints every 5000 steps: a stopped study continues where it stopped when started again.
# Writes <out-dir>/results.md (the table in docs/validation.md), resolution.png and spinUp.png.
set -euo pipefail
build=${1:-build}
out=${2:-results/stirredTankResolution}
np=${NP:-2}
baffled=${BAFFLED:-24 30 36 48}
retracted=${RETRACTED:-24 36}
hat2=${HAT2:-24 36 48}
unbaffled=${UNBAFFLED:-24 36}
here=$(cd "$(dirname "$0")/.." && pwd)
source "$here/benchmarks/benchmarkRun.sh"
benchmark_showCase stirredTank
baffledKeys() {
  common=(numerics.resolution="$1" numerics.endTime=4 numerics.settledFrom=0.5 domain.baffles=4
          impeller.centre=0,0,0.11333 impeller.shaftLength=0.20667 rags.insertTime=100 output.sliceTimes=4
          checkpoint.every=5000 checkpoint.keep=1)
}
for resolution in $baffled; do
  baffledKeys "$resolution"
  benchmark_run "baffled$resolution"
done
# The same with the blades' outline retracted by 0.45 dx (impeller.retraction): a sheet's diffuse wall sits
# about 0.95 dx beyond its markers at tau near 0.5 (docs/method.md), and the outermost markers already sit half
# a marker spacing (0.5 dx) inside the outline, so the effective tip and edges fall on the geometric ones.
for resolution in $retracted; do
  baffledKeys "$resolution"
  benchmark_run "retractedBaffled$resolution" impeller.retraction=0.45
done
# The same with the 2-point kernel (ibm.kernel=hat2), whose diffuse sheet is thinner than peskin4's.
for resolution in $hat2; do
  baffledKeys "$resolution"
  benchmark_run "hat2Baffled$resolution" ibm.kernel=hat2
done
for resolution in $unbaffled; do
  common=(numerics.resolution="$resolution" numerics.endTime=7 numerics.settledFrom=0.8 domain.baffles=0
          rags.insertTime=100 output.sliceTimes=7 checkpoint.every=5000 checkpoint.keep=1)
  benchmark_run "unbaffled$resolution"
done
/usr/bin/python3 "$here/benchmarks/stirred_tank_resolution_report.py" "$out" "$np" | tee "$out/results.md"
