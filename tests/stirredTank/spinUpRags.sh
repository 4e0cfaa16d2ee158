#!/usr/bin/env bash
# spinUpRags.sh <exe> <scene> <work> <mpirun> [flags...] -- [keys...]
# The stirred tank's spin-up runs once, without rags (rags.insertTime after its end), and a material run
# continues from its checkpoint with rags.insertTime moved after the checkpoint's time (the showCase's one
# insertion key, not each rag's): its impeller, fluid and tank series and its rag's and contact's rows from
# the restart on are byte for byte those of the same scene run from the start. A continuation whose rags
# would be in the flow at the checkpoint's time is refused as bad input (exit status 1), naming the key.
set -euo pipefail
exe=$1 scene=$2 work=$3 mpirun=$4; shift 4
flags=(); while [ $# -gt 0 ] && [ "$1" != "--" ]; do flags+=("$1"); shift; done; [ $# -gt 0 ] && shift
rm -rf "$work"; mkdir -p "$work"
run() { "$mpirun" "${flags[@]}" -np 2 "$exe" "$scene" "$@" >>"$work/log" 2>&1 </dev/null || {
  cat "$work/log"; echo "FAIL: run $* failed"; exit 1; }; }
run "$@" rags.insertTime=0.09 numerics.endTime=0.15 output.dir="$work/whole"
run "$@" rags.insertTime=100 numerics.endTime=0.06 checkpoint.every=1000000 output.dir="$work/split"
grep -q "rag1 enters at t = 100.*left out" "$work/log" || { echo "FAIL: the spin-up has a rag stage"; exit 1; }
run "$@" rags.insertTime=0.09 numerics.endTime=0.15 checkpoint.restart=latest output.dir="$work/split"
bash "$(dirname "$0")/../runner/seriesMatch.sh" "$work/whole" "$work/split" impeller.csv fluid.csv tank.csv
# The rows from the restart on (t > 0.06) match.
bash "$(dirname "$0")/../runner/rowsAfterMatch.sh" "$work/whole" "$work/split" 0.06 rag1 contact
status=0
"$mpirun" "${flags[@]}" -np 2 "$exe" "$scene" "$@" rags.insertTime=0.03 numerics.endTime=0.15 \
  checkpoint.restart=latest output.dir="$work/split" >"$work/refused.log" 2>&1 </dev/null || status=$?
[ "$status" -eq 1 ] || { cat "$work/refused.log"; echo "FAIL: exit status $status for the refused restart, expected 1"; exit 1; }
grep -q "rags\.insertTime.*differs from the checkpoint's value" "$work/refused.log" || {
  cat "$work/refused.log"; echo "FAIL: the refusal does not name rags.insertTime and why"; exit 1; }
echo "ok: the tank's spin-up continued with its rags reproduces the run with them from the start"
