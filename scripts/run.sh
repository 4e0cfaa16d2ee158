#!/usr/bin/env bash
# scripts/run.sh <showCase | path/to/scene.xml> [section.key=value ...]
#
# Installs what is missing, builds Release in build/, runs the showCase with mpirun on all cores
# (NP=<n> to change) and then draws its plots (scripts/plots/plot_run.sh). Results go to
# results/<showCase>/ unless output.dir=... says otherwise.
# A scene file path picks its showCase from the file's root element attribute showCase="..." or,
# failing that, from the folder it sits in (showCases/<name>/...).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$root/scripts/deps.sh"

if [ $# -lt 1 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  echo "usage: scripts/run.sh <showCase | path/to/scene.xml> [section.key=value ...]"
  echo "showCases:"; for d in "$root"/showCases/*/; do [ -f "$d/$(basename "$d").cpp" ] && echo "  $(basename "$d")"; done
  exit 2
fi
target=$1; shift

if [ -f "$target" ]; then
  scene=$(cd "$(dirname "$target")" && pwd)/$(basename "$target")
  name=$(sed -n 's/.*showCase="\([A-Za-z0-9_]*\)".*/\1/p' "$scene" | head -n1)
  [ -n "$name" ] || name=$(basename "$(dirname "$scene")")
  if [ ! -f "$root/showCases/$name/$name.cpp" ]; then
    echo "error: $target: cannot tell which showCase runs it (no showCase=\"...\" attribute on its root element, and its folder '$name' is not a showCase)" >&2
    exit 2
  fi
else
  name=$target
  scene="$root/showCases/$name/$name.xml"
  if [ ! -f "$root/showCases/$name/$name.cpp" ]; then
    echo "error: '$name' is neither a scene file nor a showCase. showCases:" >&2
    for d in "$root"/showCases/*/; do [ -f "$d/$(basename "$d").cpp" ] && echo "  $(basename "$d")" >&2; done
    exit 2
  fi
fi

pibm_install_deps
pibm_build "$root" --target "$name" -- -DPIBM_BUILD_TESTS=OFF -DPIBM_BUILD_BENCHMARKS=OFF

np=${NP:-$(nproc)}
# Progress lines rewrite themselves in place only on a terminal; mpirun gives rank 0 a pseudo-terminal
# even when our output goes to a file, so say it here.
if [ -t 1 ]; then export PIBM_PLAIN_PROGRESS=0; else export PIBM_PLAIN_PROGRESS=1; fi
# One MPI rank per core: the solid's BLAS and CHOLMOD's OpenMP must not start threads of their own.
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} OMP_THREAD_LIMIT=${OMP_THREAD_LIMIT:-1}
source "$root/scripts/mpiFlags.sh"
pibm_mpirun_flags "$np"
mpiflags=(-x PIBM_PLAIN_PROGRESS "${PIBM_MPIRUN_FLAGS[@]}")

outdir="results/$name"
for arg in "$@"; do case $arg in output.dir=*) outdir=${arg#output.dir=} ;; esac; done

cd "$root"
echo "palabos-ibm: running $name on $np MPI ranks: $scene $*"
set +e
mpirun "${mpiflags[@]}" -np "$np" "$root/build/showCases/$name/$name" "$scene" "output.dir=$outdir" "$@"
status=$?
set -e
if [ $status -eq 0 ]; then
  # The PNGs, drawn from the run's CSV series and summary.json (matplotlib).
  "$root/scripts/plots/plot_run.sh" "$name" "$outdir" || {
    status=$?; echo "error: the plots of $outdir failed; redraw with scripts/plots/plot_run.sh $name $outdir" >&2; }
  echo "palabos-ibm: results in $(cd "$outdir" && pwd)/"
fi
exit $status
