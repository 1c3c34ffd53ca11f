#!/usr/bin/env bash
# Frames per second of the demo's replay rendered through deploy/slurm/submit.sh with 1 and 2 Slurm
# tasks, and the merge job's share of the whole, on a single-node cluster of its own
# (tests/slurm_cluster.sh: as root, with setup.sh's packages). Printed, not asserted.
#   tests/bench/farm_bench.sh [PREVIS]   (default build/app/previs; SIZE, FPS and TASK_COUNTS from
#                                         the environment: 960x540, 2, "1 2")
set -euo pipefail
source_dir=$(realpath "$(dirname "$0")/../..")
previs=$(realpath "${1:-$source_dir/build/app/previs}")
size=${SIZE:-960x540} fps=${FPS:-2} task_counts=${TASK_COUNTS:-1 2}
show=$source_dir/venues/demo/show.json

work=$(mktemp -d)
chmod 755 "$work"  # munged's socket must be reachable through every folder above it
# shellcheck source=tests/slurm_cluster.sh
source "$source_dir/tests/slurm_cluster.sh"
cleanup() {
  slurm_cluster_stop
  rm -rf "$work"
}
trap cleanup EXIT
slurm_cluster_start "$work/cluster" || {
  echo "farm_bench: no Slurm: $slurm_cluster_why" >&2
  exit 1
}
cd "$work"  # the job logs

export PREVIS=$previs  # for the jobs
now() { date +%s.%N; }
calc() { awk "BEGIN { printf \"%.3f\", $1 }"; }

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "renderer: $("$previs" --gl-info | sed -n 's/^renderer: //p') (one llvmpipe thread per task)"
echo "demo replay, $size at $fps fps, through deploy/slurm/submit.sh (render array, then the merge job):"
printf '%6s %7s %9s %9s %8s %12s\n' tasks frames render_s frames/s merge_s merge_share
base=
for tasks in $task_counts; do
  out=$work/frames-$tasks video=$work/replay-$tasks.mp4
  # From submission, as a user waits: the render ends with the last frame written, the merge
  # (Slurm starting it once the array is done, then ffmpeg) with the video.
  start=$(now)
  TASKS=$tasks FPS=$fps SIZE=$size SHOW=$show OUT=$out VIDEO=$video "$source_dir/deploy/slurm/submit.sh" --wait >/dev/null
  rendered=$(find "$out" -name 'frame-*.png' -printf '%T@\n' | sort -n | tail -n1)
  merged=$(stat -c %.9Y "$video")
  frames=$(find "$out" -name 'frame-*.png' | wc -l)
  render_s=$(calc "$rendered - $start") merge_s=$(calc "$merged - $rendered")
  rate=$(calc "$frames / $render_s")
  base=${base:-$rate}
  printf '%6d %7d %9.1f %9.2f %8.1f %11.1f%%   %.2fx\n' "$tasks" "$frames" "$render_s" "$rate" "$merge_s" \
    "$(calc "100 * $merge_s / ($render_s + $merge_s)")" "$(calc "$rate / $base")"
done
