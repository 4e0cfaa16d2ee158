#!/usr/bin/env bash
# SPDX-License-Identifier: AGPL-3.0-or-later
# scripts/plots/plot_run.sh <showCase> <results dir>: the PNGs of a finished run, drawn from the CSV series
# and summary.json it wrote (matplotlib, no display). scripts/run.sh and the Slurm scripts call it after a
# run; run it by hand to redraw. Non-zero exit when a plot fails (the message names the file).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/../deps.sh"
[ $# -eq 2 ] || { echo "usage: scripts/plots/plot_run.sh <showCase> <results dir>" >&2; exit 2; }
name=$1 results=$2

# The plot scripts of each showCase (the PNGs it ends with).
case $name in
  flappingFlag | flappingFilament) plots=(plot_trailing_edge.py) ;;  # trailing_edge.png
  waterTunnel) plots=(plot_rag_displacements.py plot_slices.py) ;;   # displacements.png, slices.png (Figure 5)
  stirredTank) plots=(plot_slices.py) ;;                              # slices.png (Figure 6)
  *) plots=() ;;
esac
[ ${#plots[@]} -gt 0 ] || exit 0
python=$(pibm_python) || exit 1
for plot in "${plots[@]}"; do
  "$python" "$here/$plot" "$results"
done
