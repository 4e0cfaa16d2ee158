#!/usr/bin/env bash
# pibm_mpirun_flags NP: fills the array PIBM_MPIRUN_FLAGS with the mpirun (Open MPI) options a run on NP
# ranks needs here. Sourced by scripts/run.sh and benchmarks/accuracyCost.sh.
#   --allow-run-as-root  Open MPI refuses root without it (containers, CI)
#   --oversubscribe      more ranks than cores
#   --bind-to none       fewer ranks than cores: Open MPI pins every mpirun's ranks from core 0 up, so two
#                        runs side by side would share cores while others idle
pibm_mpirun_flags() {
  local np=$1 cores
  cores=$(nproc 2>/dev/null || echo 1)
  PIBM_MPIRUN_FLAGS=()
  [ "$(id -u)" -eq 0 ] && PIBM_MPIRUN_FLAGS+=(--allow-run-as-root)
  [ "$np" -gt "$cores" ] && PIBM_MPIRUN_FLAGS+=(--oversubscribe)
  [ "$np" -lt "$cores" ] && PIBM_MPIRUN_FLAGS+=(--bind-to none)
  return 0
}
