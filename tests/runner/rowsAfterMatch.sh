#!/usr/bin/env bash
# rowsAfterMatch.sh <whole dir> <split dir> <t> <series ...>: for each series (a CSV named <series>.csv), the rows
# of the run from the start with time (first column) after t are byte for byte the rows of the restarted run,
# which must have some. Exit 1 naming the first that differs. The work files go next to the runs' folders.
set -euo pipefail
whole=$1 split=$2 t=$3; shift 3
work=$(dirname "$whole")
for series in "$@"; do
  awk -F, -v t="$t" 'NR > 1 && $1 > t' "$whole/$series.csv" >"$work/whole_$series.rows"
  awk -F, 'NR > 1' "$split/$series.csv" >"$work/split_$series.rows"
  [ -s "$work/split_$series.rows" ] || { echo "FAIL: $series.csv empty after the restart"; exit 1; }
  cmp "$work/whole_$series.rows" "$work/split_$series.rows" || { echo "FAIL: $series differs after the restart"; exit 1; }
done
