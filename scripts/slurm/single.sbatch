#!/usr/bin/env bash
# One Slurm job running a palabos-ibm showCase to its end.
#   sbatch scripts/slurm/single.sbatch flappingFlag [section.key=value ...]
# Edit the #SBATCH lines for your cluster (partition, account, nodes, tasks, time).
#SBATCH --job-name=palabos-ibm
#SBATCH --nodes=1
#SBATCH --ntasks=32
#SBATCH --time=24:00:00
#SBATCH --output=palabos-ibm-%j.out
# Slurm sends SIGUSR1 to the job's processes 10 minutes before the time limit: the run then writes a
# checkpoint and stops cleanly (status "checkpointed" in summary.json); resubmit with
# checkpoint.restart=latest, or use chained.sbatch, which does that for you.
#SBATCH --signal=USR1@600
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-$(pwd)}"
name=${1:?usage: sbatch single.sbatch <showCase> [overrides]}; shift
# Modules: load your cluster's compiler, MPI and parallel HDF5 here if palabos-ibm was built with them,
# e.g.  module load gcc openmpi hdf5/parallel
exe=build/showCases/$name/$name
[ -x "$exe" ] || { echo "build first: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j"; exit 2; }
out=results/$name
for arg in "$@"; do case $arg in output.dir=*) out=${arg#output.dir=} ;; esac; done
# One MPI rank per core: the solid's BLAS and CHOLMOD's OpenMP must not start threads of their own.
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} OMP_THREAD_LIMIT=${OMP_THREAD_LIMIT:-1}
srun "$exe" "showCases/$name/$name.xml" "output.dir=$out" "$@"
# The PNGs, drawn from the run's CSV series (matplotlib, needs no display).
scripts/plots/plot_run.sh "$name" "$out" ||
  echo "palabos-ibm: the plots failed; redraw them with scripts/plots/plot_run.sh $name $out"
