#!/usr/bin/env bash
# A chain of Slurm jobs that runs a showCase to its end time across wall-time limits: each job
# continues from the last checkpoint and, if it had to stop at its limit, resubmits itself.
#   sbatch scripts/slurm/chained.sbatch flappingFlag [section.key=value ...]
#SBATCH --job-name=palabos-ibm-chain
#SBATCH --nodes=1
#SBATCH --ntasks=32
#SBATCH --time=04:00:00
#SBATCH --output=palabos-ibm-%j.out
#SBATCH --signal=USR1@600
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-$(pwd)}"
name=${1:?usage: sbatch chained.sbatch <showCase> [overrides]}; shift
out=results/$name
for arg in "$@"; do case $arg in output.dir=*) out=${arg#output.dir=} ;; esac; done
exe=build/showCases/$name/$name
[ -x "$exe" ] || { echo "build first: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j"; exit 2; }
# Module loads for your cluster go here (compiler, MPI, parallel HDF5).

restart=()
[ -f "$out/checkpoints/latest" ] && restart=(checkpoint.restart=latest)
# A checkpoint every hour as insurance; SIGUSR1 (above) gives the last one before the limit.
# One MPI rank per core: the solid's BLAS and CHOLMOD's OpenMP must not start threads of their own.
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} OMP_THREAD_LIMIT=${OMP_THREAD_LIMIT:-1}
srun "$exe" "showCases/$name/$name.xml" "output.dir=$out" checkpoint.every=${CHECKPOINT_EVERY:-20000} \
  "${restart[@]}" "$@"
status=$(sed -n 's/.*"status": "\([a-z]*\)".*/\1/p' "$out/summary.json" | head -n1)
echo "palabos-ibm: job $SLURM_JOB_ID ended with status '$status'"
if [ "$status" = checkpointed ]; then
  echo "palabos-ibm: resubmitting to continue from $(cat "$out/checkpoints/latest")"
  sbatch "${SLURM_SUBMIT_DIR:-.}/scripts/slurm/chained.sbatch" "$name" "$@"
elif [ "$status" = completed ]; then
  # The PNGs, drawn from the run's CSV series (matplotlib, needs no display).
  scripts/plots/plot_run.sh "$name" "$out" ||
    echo "palabos-ibm: the plots failed; redraw them with scripts/plots/plot_run.sh $name $out"
fi
