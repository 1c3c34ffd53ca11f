#!/usr/bin/env bash
# Prints the README's fixture-count table: `previs bench --fixtures N` for N = 1 .. 512, spread
# and overlapped, with cached shadows and without, with the fixtures' bodies and without. Median frame time in ms; the machine is
# shared, so compare columns of one run, not runs of different days.
set -euo pipefail
previs=${1:-build/app/previs}
size=${SIZE:-1280x720}
frames=${FRAMES:-20}
median() { "$previs" bench --size "$size" --frames "$frames" "$@" | awk '/^median/ {print $2}'; }
echo "renderer: $("$previs" --gl-info | sed -n 's/^renderer: //p'), $size, median of $frames frames (ms)"
echo
echo "| fixtures | spread, shadows | spread, no shadows | spread, shadows, no bodies | overlap, shadows | overlap, no shadows |"
echo "|---:|---:|---:|---:|---:|---:|"
for n in 1 8 32 128 512; do
  echo "| $n | $(median --fixtures "$n") | $(median --fixtures "$n" --no-shadows) |" \
       "$(median --fixtures "$n" --no-bodies) |" \
       "$(median --fixtures "$n" --overlap) | $(median --fixtures "$n" --overlap --no-shadows) |"
done
