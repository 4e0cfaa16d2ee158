#!/bin/bash
# checkSummary.sh <summary.json> <key> <low> <high>...: each numeric key must lie in [low, high].
json=$1; shift
status=0
while [ $# -ge 3 ]; do
  value=$(grep -o "\"$1\": *[-0-9.eE+]*" "$json" | head -1 | sed 's/.*: *//')
  if [ -z "$value" ] || ! awk -v v="$value" -v lo="$2" -v hi="$3" 'BEGIN { exit !(v >= lo && v <= hi) }'; then
    echo "$1 = '$value' not in [$2, $3]"; status=1
  else
    echo "$1 = $value in [$2, $3]"
  fi
  shift 3
done
exit $status
