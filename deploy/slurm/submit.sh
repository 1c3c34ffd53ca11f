#!/usr/bin/env bash
# Submits a whole replay to Slurm: an array of TASKS render tasks (render.sbatch), then the merge
# (merge.sbatch), which starts only once every task succeeded and is cancelled if one failed.
#   TASKS=16 FPS=30 SIZE=1920x1080 SHOW=/shared/show.json OUT=/shared/frames deploy/slurm/submit.sh [--wait]
# Prints the two job ids. --wait: returns when the merge has ended, with its exit status.
# Slurm's own SBATCH_* variables (SBATCH_PARTITION, SBATCH_ACCOUNT, ...) reach both jobs.
set -euo pipefail
here=$(dirname "$0")

# What to render; each can be set from the environment.
TASKS=${TASKS:-4}                         # array tasks, each one contiguous chunk of the frames
FPS=${FPS:-30}
SIZE=${SIZE:-1920x1080}
SHOW=${SHOW:-venues/demo/show.json}       # a path every node can read
OUT=${OUT:-frames}                        # a folder on storage every node shares
VIDEO=${VIDEO:-$OUT.mp4}
FROM=${FROM:-} TO=${TO:-} HOLD=${HOLD:-}  # the cues and hold of the timeline; empty: previs's defaults
PREVIS=${PREVIS:-previs}                  # the previs binary, here and on the nodes
export PREVIS

wait_merge=()
case ${1:-} in
  --wait) wait_merge=(--wait) ;;
  "") ;;
  *) echo "submit.sh: unknown option $1 (only --wait)" >&2; exit 2 ;;
esac

# The timeline must be the same for the render and the merge: the merge checks its frame count.
timeline=("$SHOW" --fps "$FPS")
[[ -n $FROM ]] && timeline+=(--from "$FROM")
[[ -n $TO ]] && timeline+=(--to "$TO")
[[ -n $HOLD ]] && timeline+=(--hold "$HOLD")
render=("${timeline[@]}" --out "$OUT" --size "$SIZE")
merge=("${timeline[@]}" --merge "$OUT" --video "$VIDEO")

# A typo fails here in one line, not in every task of the array.
"$PREVIS" replay "${render[@]}" --shard "0/$TASKS" --resume --check >/dev/null

# --parsable prints "id" or "id;cluster".
array=$(sbatch --parsable --array="0-$((TASKS - 1))" "$here/render.sbatch" "${render[@]}")
array=${array%%;*}
echo "render: job $array ($TASKS tasks)"
echo -n "merge: job "
sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes "${wait_merge[@]}" \
  "$here/merge.sbatch" "${merge[@]}"
