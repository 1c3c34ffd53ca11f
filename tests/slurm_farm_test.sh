#!/usr/bin/env bash
# The Slurm recipe (deploy/slurm) on a real Slurm: a single-node cluster of Debian's packages in a
# temporary folder (tests/slurm_cluster.sh) renders the demo's replay as a 4-task array and the
# merge job encodes it. Every frame must equal an unsharded run's bytes and the video must hold
# every frame; a requeued task must render only the frames missing from its chunk.
#   tests/slurm_farm_test.sh PREVIS SOURCE_DIR   (ctest slurm_farm)
# Where Slurm cannot start (not root, a package missing, a daemon failing) it says why in one line
# and exits 77, which ctest counts as skipped (tests/check_skips.sh fails CI on it).
set -euo pipefail
previs=$(realpath "$1")
source_dir=$(realpath "$2")
show=$source_dir/venues/demo/show.json
# Small frames at 4 fps: the whole demo (some 190 frames) in well under a minute on 2 cores.
fps=4 size=96x54

work=$(mktemp -d)
chmod 755 "$work"  # munged's socket must be reachable through every folder above it
# shellcheck source=tests/slurm_cluster.sh
source "$source_dir/tests/slurm_cluster.sh"
cleanup() {
  slurm_cluster_stop
  rm -rf "$work"
}
trap cleanup EXIT

skip() {
  echo "slurm_farm_test: skipped: $1"
  exit 77
}
command -v ffmpeg >/dev/null || skip "ffmpeg is not installed (setup.sh installs it as root)"
slurm_cluster_start "$work/cluster" || skip "$slurm_cluster_why"

fail() {
  echo "slurm_farm_test: $1" >&2
  for log in "$work"/submit.out "$work"/jobs/*.out; do
    [[ -e $log ]] && sed "s|^|${log##*/}: |" "$log" >&2
  done
  exit 1
}

"$previs" replay "$show" --out "$work/whole" --fps "$fps" --size "$size" >/dev/null

# The job logs (previs-render-*.out) go to the folder sbatch is called from.
mkdir "$work/jobs"
cd "$work/jobs"
# Bounded, so that the EXIT trap stops the cluster before ctest's TIMEOUT would kill this script.
TASKS=4 FPS=$fps SIZE=$size SHOW=$show OUT=$work/frames VIDEO=$work/replay.mp4 PREVIS=$previs \
  timeout 480 "$source_dir/deploy/slurm/submit.sh" --wait >"$work/submit.out" || fail "the array or the merge failed"
array=$(sed -n 's/^render: job \([0-9]*\) .*/\1/p' "$work/submit.out")

frames_equal() {
  diff <(cd "$work/whole" && ls) <(cd "$work/frames" && ls) >&2 || fail "the farm's frames are not the unsharded run's"
  local f
  for f in "$work"/whole/*; do
    cmp "$f" "$work/frames/${f##*/}" || fail "${f##*/} differs from the unsharded run's"
  done
}
frames_equal
count=$(find "$work/whole" -name 'frame-*.png' | wc -l)
((count > 100)) || fail "the unsharded run wrote only $count frames"
encoded=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 \
  "$work/replay.mp4")
[[ $encoded == "$count" ]] || fail "replay.mp4 holds $encoded frames, not $count"
echo "slurm_farm_test: $count frames from 4 tasks equal the unsharded run's; replay.mp4 holds them all"

# A task that lost frames (its node died) and is requeued renders those and no other: a frame
# it rewrote would be a new file (the writes are renames of a new file into place), so every other
# frame keeps its inode. (The lost frames' new inodes may reuse the old numbers: not compared.)
# Two frames in the middle of the second quarter: task 1's, however the chunks round.
k=$((count * 3 / 8))
lost=("$work/frames/frame-$(printf %05d "$k").png" "$work/frames/frame-$(printf %05d $((k + 1))).png")
kept_inodes() { stat -c '%n %i' "$work"/frames/*.png | grep -v -F -e "${lost[0]}" -e "${lost[1]}"; }
kept_inodes >"$work/inodes-before"
rm "${lost[@]}"
scontrol requeue "${array}_1"
slurm_wait_for 120 slurm_no_jobs || fail "the requeued task did not end"
[[ -e ${lost[0]} && -e ${lost[1]} ]] || fail "the requeued task did not render its missing frames"
frames_equal
kept_inodes | diff "$work/inodes-before" - >&2 || fail "the requeued task rewrote frames it had not lost"
echo "slurm_farm_test: the requeued task rendered its 2 missing frames and no other"
