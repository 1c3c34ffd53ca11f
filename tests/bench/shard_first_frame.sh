#!/usr/bin/env bash
# A farm shard's first frame against its later ones (issue 26's farm goal: at most 2x): `previs
# replay --shard K/N --out DIR` of the demo, as a farm task runs it, timed from the process's
# start to each frame's file (its modification time: frames are encoded and written on a worker
# while the next one renders, so a frame's file lands about one frame after it was drawn).
# Prints the first frame's time since the start (start-up, the first frame's own work and its
# writing) and the median gap between later frames' files, and their ratio. Printed, not asserted.
#   tests/bench/shard_first_frame.sh [PREVIS]   (default build/app/previs; SIZE, FPS, SHARD and
#                                                RUNS from the environment: 960x540, 4, 0/4, 3)
set -euo pipefail
source_dir=$(realpath "$(dirname "$0")/../..")
previs=$(realpath "${1:-$source_dir/build/app/previs}")
size=${SIZE:-960x540} fps=${FPS:-4} shard=${SHARD:-0/4} runs=${RUNS:-3}
show=$source_dir/venues/demo/show.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "renderer: $("$previs" --gl-info | sed -n 's/^renderer: //p'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "demo replay, $size at $fps fps, shard $shard, $runs runs (ms):"
printf '%4s %7s %12s %12s %7s\n' run frames first_frame later_median ratio
for run in $(seq "$runs"); do
  out=$work/frames-$run
  start=$(date +%s%N)
  "$previs" replay "$show" --out "$out" --size "$size" --fps "$fps" --shard "$shard" --no-network >/dev/null 2>&1
  # Each frame's file time since the start, in ms, in frame order.
  mapfile -t times < <(find "$out" -name 'frame-*.png' -printf '%f %T@\n' | sort |
                       awk -v s="$start" '{ printf "%.1f\n", ($2 * 1e9 - s) / 1e6 }')
  first=${times[0]}
  median=$(for ((i = 1; i < ${#times[@]}; ++i)); do echo "${times[i]} ${times[i - 1]}"; done |
           awk '{ print $1 - $2 }' | sort -n | awk '{ g[NR] = $1 } END { print NR % 2 ? g[(NR + 1) / 2] : (g[NR / 2] + g[NR / 2 + 1]) / 2 }')
  awk -v run="$run" -v n="${#times[@]}" -v first="$first" -v median="$median" \
    'BEGIN { printf "%4d %7d %12.1f %12.1f %6.2fx\n", run, n, first, median, first / median }'
done
