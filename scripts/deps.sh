#!/usr/bin/env bash
# Installs the Debian packages palabos-ibm needs, only those missing, and says what and why.
# Idempotent: on a machine that has everything it prints nothing and changes nothing.
# Sourced by scripts/run.sh and scripts/test.sh; can be run alone.
set -euo pipefail

# package  why
PIBM_PACKAGES=(
  "cmake:build system"
  "g++:C++17 compiler"
  "make:build tool"
  "libplb-dev:Palabos 1.5, the lattice Boltzmann library the plugin extends"
  "libeigen3-dev:sparse linear algebra for the solid solver"
  "libsuitesparse-dev:CHOLMOD, the solid solver's sparse Cholesky"
  "libopenblas0-serial:a fast single-threaded BLAS under CHOLMOD"
  "nlohmann-json3-dev:JSON for summary.json and checkpoints"
  "libtinyxml-dev:XML reader used by Palabos"
  "libopenmpi-dev:MPI for parallel runs"
  "openmpi-bin:mpirun"
  "libhdf5-openmpi-dev:parallel HDF5 for field output"
  "libgtest-dev:GoogleTest, for scripts/test.sh"
  "libbenchmark-dev:Google Benchmark, for benchmarks/"
  "python3-matplotlib:the plots a run ends with (scripts/plots/) and the accuracy-cost report"
  "python3-numpy:arrays for the plot scripts"
  "python3-h5py:the tests' checks of the HDF5 field output"
)

pibm_missing_packages() {
  local entry pkg
  for entry in "${PIBM_PACKAGES[@]}"; do
    pkg=${entry%%:*}
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      echo "$entry"
    fi
  done
}

pibm_install_deps() {
  local missing
  mapfile -t missing < <(pibm_missing_packages)
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "palabos-ibm: installing missing Debian packages:"
  local names=() entry
  for entry in "${missing[@]}"; do
    echo "  ${entry%%:*}  (${entry#*:})"
    names+=("${entry%%:*}")
  done
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null; then sudo="sudo"; else
      echo "error: not root and no sudo; install them with: apt-get install ${names[*]}" >&2; return 1
    fi
  fi
  # Package lists are absent on a fresh image: update them first, once.
  if [ -z "$(ls -A /var/lib/apt/lists 2>/dev/null | grep -v -e lock -e partial)" ]; then
    $sudo apt-get update -qq
  fi
  if ! DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${names[@]}" >/tmp/pibm-apt.log 2>&1; then
    # Stale lists: update and try once more.
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${names[@]}" \
      >/tmp/pibm-apt.log 2>&1 || { echo "error: apt-get install failed, see /tmp/pibm-apt.log" >&2; return 1; }
  fi
  echo "palabos-ibm: packages installed."
}

# pibm_python: prints a Python 3 that can import matplotlib and numpy (PIBM_PYTHON, else python3 on the
# PATH, else Debian's /usr/bin/python3, which the packages above install into); fails with a message.
pibm_python() {
  local candidate
  for candidate in ${PIBM_PYTHON:-} python3 /usr/bin/python3; do
    if command -v "$candidate" >/dev/null && "$candidate" -c "import matplotlib, numpy" 2>/dev/null; then
      command -v "$candidate"; return 0
    fi
  done
  echo "error: no python3 with matplotlib and numpy (apt-get install python3-matplotlib python3-numpy," \
       "or set PIBM_PYTHON)" >&2
  return 1
}

# pibm_build <root> [--target <t>] [-- <cmake configure options>]: configure Release in build/ and build
# (the target, or everything) with all cores.
pibm_build() {
  local root=$1; shift
  local target=()
  if [ "${1:-}" = "--target" ]; then target=(--target "$2"); shift 2; fi
  [ "${1:-}" = "--" ] && shift
  local jobs; jobs=$(nproc)
  mkdir -p "$root/build"
  cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release "$@" >"$root/build/configure.log" 2>&1 || {
    cat "$root/build/configure.log" >&2; echo "error: cmake configure failed (log: build/configure.log)" >&2; return 1; }
  echo "palabos-ibm: building ${target[1]:-everything} in build/ (Release, $jobs jobs)"
  cmake --build "$root/build" -j "$jobs" "${target[@]}"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  pibm_install_deps
fi
