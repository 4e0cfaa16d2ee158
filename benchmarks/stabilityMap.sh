#!/usr/bin/env bash
# benchmarks/stabilityMap.sh [build-dir] [cellsPerLength] [steps]: the full stability grid of issue 4
# (tests/fsi/SheetInFlow.h) as a Markdown table on stdout; the table in docs/fsi.md comes from it.
set -euo pipefail
build=${1:-build}
"$build/tests/fsi/fsiStabilityMap" "${2:-8}" "${3:-2000}"
