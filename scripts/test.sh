#!/usr/bin/env bash
# scripts/test.sh [ctest arguments...]
# Installs what is missing, builds everything (Release) in build/, and runs the whole suite with
# ctest: unit tests, physics tests, and MPI tests under mpirun -np 2. Non-zero exit on any failure.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
source "$root/scripts/deps.sh"
pibm_install_deps
start=$(date +%s)
pibm_build "$root" -- -DPIBM_BUILD_TESTS=ON -DPIBM_BUILD_BENCHMARKS=ON
built=$(date +%s)
cd "$root/build"
set +e
# One process per core: the solid's BLAS and CHOLMOD's OpenMP must not start threads of their own.
export OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1} OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} OMP_THREAD_LIMIT=${OMP_THREAD_LIMIT:-1}
ctest --output-on-failure -j "$(nproc)" "$@"
status=$?
set -e
end=$(date +%s)
echo "palabos-ibm: build $((built - start)) s, tests $((end - built)) s"
exit $status
