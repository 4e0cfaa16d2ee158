#!/usr/bin/env bash
# spinUp.sh <exe> <spin-up scene> <scene with structures> <work> <mpirun> [flags...] -- [keys...]
# A fluid-only spin-up (the rotor alone) checkpointed at t = 0.5, continued by a scene that adds two sheets
# inserted at t = 0.75 (the same fluid and rotor), against that scene run from the start: the rotor's and the
# fluid's series and the sheets' series from their insertion on are identical. A scene whose sheet would
# be present at the checkpoint's time is refused as bad input (exit status 1), naming the key.
set -euo pipefail
exe=$1 spinup=$2 scene=$3 work=$4 mpirun=$5; shift 5
flags=(); while [ $# -gt 0 ] && [ "$1" != "--" ]; do flags+=("$1"); shift; done; [ $# -gt 0 ] && shift
rm -rf "$work"; mkdir -p "$work"
later=(rag1.insertTime=0.75 rag2.insertTime=0.75)
run() { "$mpirun" "${flags[@]}" -np 1 "$exe" "$@" >>"$work/log" 2>&1 || { cat "$work/log"; echo "FAIL: run $* failed"; exit 1; }; }
run "$scene" "$@" "${later[@]}" numerics.endTime=1.5 output.dir="$work/whole"
run "$spinup" "$@" numerics.endTime=0.5 checkpoint.every=1000000 output.dir="$work/split"
run "$scene" "$@" "${later[@]}" numerics.endTime=1.5 checkpoint.restart=latest output.dir="$work/split"
bash "$(dirname "$0")/seriesMatch.sh" "$work/whole" "$work/split" rotor.csv fluid.csv
# The rows from the restart on (t > 0.5) match.
bash "$(dirname "$0")/rowsAfterMatch.sh" "$work/whole" "$work/split" 0.5 rag1 rag2
# Refused: rag1 present at the checkpoint's time (its insertion before t = 0.5).
status=0
"$mpirun" "${flags[@]}" -np 1 "$exe" "$scene" "$@" rag1.insertTime=0.25 rag2.insertTime=0.75 numerics.endTime=1.5 \
  checkpoint.restart=latest output.dir="$work/split" >"$work/refused.log" 2>&1 </dev/null || status=$?
[ "$status" -eq 1 ] || { cat "$work/refused.log"; echo "FAIL: exit status $status for the refused restart, expected 1"; exit 1; }
grep -q "rag1\.insertTime.*puts rag1 into the flow before the checkpoint's time" "$work/refused.log" || {
  cat "$work/refused.log"; echo "FAIL: the refusal does not name rag1.insertTime and why"; exit 1; }
echo "ok: a spin-up continued with structures added reproduces the run with them from the start"
