#!/usr/bin/env bash
# Submits a whole replay to Slurm: an array of TASKS render tasks (render.sbatch), then the merge
# (merge.sbatch), which starts only once every task succeeded and is cancelled if one failed.
#   TASKS=16 FPS=30 SIZE=1920x1080 SHOW=/shared/show.json OUT=/shared/frames deploy/slurm/submit.sh [--wait]
# Prints the two job ids. --wait: returns once the merge has ended, 0 if it completed, 1 if it
# failed or was cancelled because a render task failed.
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

wait=0
case ${1:-} in
  --wait) wait=1 ;;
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
merge_job=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes "$here/merge.sbatch" "${merge[@]}")
merge_job=${merge_job%%;*}
echo "merge: job $merge_job"
((wait)) || exit 0

# Not sbatch --wait: it returns 0 for a merge cancelled because a render task failed.
state() { scontrol show job -o "$merge_job" | grep -o "$1=[^ ]*" | cut -d= -f2; }
while [[ $(state JobState) =~ ^(PENDING|CONFIGURING|RUNNING|COMPLETING|SUSPENDED|REQUEUED|RESIZING)$ ]]; do
  sleep 2
done
echo "merge: $(state JobState) ($(state Reason))"
[[ $(state JobState) == COMPLETED ]]
