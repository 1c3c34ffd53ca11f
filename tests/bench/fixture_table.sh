#!/usr/bin/env bash
# Prints the README's fixture-count table: `previs bench --fixtures N` for N = 1 .. 512, spread
# and overlapped, with cached shadows and without, with the fixtures' bodies and without. Median
# frame time in ms; with ROUNDS > 1 the median of that many runs per cell, the cells taken in turn
# each round, so that a burst of load elsewhere on the machine touches every column alike. The
# machine is shared, so compare columns of one run, not runs of different days.
set -euo pipefail
previs=${1:-build/app/previs}
size=${SIZE:-1280x720}
frames=${FRAMES:-20}
rounds=${ROUNDS:-1}
counts=(${COUNTS:-1 8 32 128 512})
columns=("" "--no-shadows" "--no-bodies" "--overlap" "--overlap --no-shadows" "--overlap --no-bodies")
declare -A runs
for _ in $(seq "$rounds"); do
  for n in "${counts[@]}"; do
    for c in "${!columns[@]}"; do
      # shellcheck disable=SC2086  # a column is a list of flags
      runs[$n,$c]+="$("$previs" bench --size "$size" --frames "$frames" --fixtures "$n" ${columns[$c]} |
                     awk '/^median/ {print $2}') "
    done
  done
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
echo "renderer: $("$previs" --gl-info | sed -n 's/^renderer: //p'), $size, median of $frames frames, the median of $rounds runs (ms)"
echo
echo "| fixtures | spread, shadows | spread, no shadows | spread, shadows, no bodies | overlap, shadows | overlap, no shadows | overlap, shadows, no bodies |"
echo "|---:|---:|---:|---:|---:|---:|---:|"
for n in "${counts[@]}"; do
  row="| $n |"
  for c in "${!columns[@]}"; do row+=" $(echo "${runs[$n,$c]}" | median) |"; done
  echo "$row"
done
