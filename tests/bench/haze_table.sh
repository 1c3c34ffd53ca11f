#!/usr/bin/env bash
# Prints the README's haze table: `previs bench` for the demo and for the generated rig of
# `--fixtures N` (N = 32, 128, 512, spread and overlapped), in clear air and in HAZE % haze,
# median frame time in ms and the ratios the goals are stated in. The machine is shared, so
# compare columns of one run, not runs of different days.
set -euo pipefail
previs=${1:-build/app/previs}
size=${SIZE:-1280x720}
frames=${FRAMES:-10}
haze=${HAZE:-30}
median() { "$previs" bench --size "$size" --frames "$frames" "$@" | awk '/^median/ {print $2}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2fx", a / b }'; }
echo "renderer: $("$previs" --gl-info | sed -n 's/^renderer: //p'), $size, median of $frames frames (ms), haze $haze %"
echo
clear=$(median --haze 0); hazy=$(median --haze "$haze")
echo "| demo | clear | haze | haze / clear |"
echo "|---|---:|---:|---:|"
echo "| demo | $clear | $hazy | $(ratio "$hazy" "$clear") |"
echo
echo "| fixtures | spread, clear | spread, haze | overlap, clear | overlap, haze |"
echo "|---:|---:|---:|---:|---:|"
declare -A t
for n in 32 128 512; do
  t[$n,sc]=$(median --fixtures "$n" --haze 0); t[$n,sh]=$(median --fixtures "$n" --haze "$haze")
  t[$n,oc]=$(median --fixtures "$n" --overlap --haze 0); t[$n,oh]=$(median --fixtures "$n" --overlap --haze "$haze")
  echo "| $n | ${t[$n,sc]} | ${t[$n,sh]} | ${t[$n,oc]} | ${t[$n,oh]} |"
done
echo "| 512 / 32 | $(ratio "${t[512,sc]}" "${t[32,sc]}") | $(ratio "${t[512,sh]}" "${t[32,sh]}") |" \
     "$(ratio "${t[512,oc]}" "${t[32,oc]}") | $(ratio "${t[512,oh]}" "${t[32,oh]}") |"
