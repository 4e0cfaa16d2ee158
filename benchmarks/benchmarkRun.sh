#!/bin/bash
# Sourced by the benchmark drivers (stirredTankContact.sh, stirredTankResolution.sh, waterTunnel.sh), after they
# set build, out, np and here. benchmark_showCase NAME sets exe and scene to the showCase NAME of $build and its
# shipped scene, makes $out and sets the mpirun flags for $np ranks. benchmark_run NAME KEYS... runs the
# showCase $exe on $scene with the keys in the array `common`, then KEYS, into $out/NAME on $np ranks
# (PIBM_MPIRUN_FLAGS from scripts/mpiFlags.sh), its log in $out/NAME.log. A run that completed is not run
# again; one with a checkpoint continues from its latest. Prints one line: the run's status.
benchmark_run() {
  local name=$1
  shift
  local dir=$out/$name
  if grep -qs '"status": *"completed"' "$dir/summary.json"; then echo "$name: completed before"; return; fi
  local restart=()
  [ -f "$dir/checkpoints/latest" ] && restart=(checkpoint.restart=latest)
  mpirun "${PIBM_MPIRUN_FLAGS[@]}" -np "$np" "$exe" "$scene" "${common[@]}" "$@" output.dir="$dir" "${restart[@]}" \
    > "$out/$name.log" 2>&1 || echo "$name: exit $?"
  echo "$name: $(grep -o '"status": *"[a-z]*"' "$dir/summary.json")"
}

benchmark_showCase() {
  exe=$build/showCases/$1/$1
  scene=$here/showCases/$1/$1.xml
  mkdir -p "$out"
  source "$here/scripts/mpiFlags.sh"
  pibm_mpirun_flags "$np"
}
