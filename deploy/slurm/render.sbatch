#!/usr/bin/env bash
# One chunk of a replay's frames per array task (deploy/slurm/submit.sh submits it):
#   sbatch --array=0-$((N-1)) render.sbatch SHOW --out DIR --fps F --size WxH [--from ..] [--to ..] [--hold ..]
# Task K of N renders the K-th of N contiguous chunks into DIR, a folder every node sees, with the
# names and bytes of an unsharded run. --resume: a requeued or rerun task renders only the frames
# its last run did not finish, so a lost node costs only its missing frames.
#SBATCH --job-name=previs-render
#SBATCH --cpus-per-task=1
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=previs-render-%A_%a.out
set -euo pipefail

# Without a GPU, Mesa's llvmpipe starts a thread per core of the node in every task unless told
# otherwise; the tasks sharing a node would then fight over its cores. One thread per CPU given.
export LP_NUM_THREADS=${LP_NUM_THREADS:-${SLURM_CPUS_PER_TASK:-1}}

previs=${PREVIS:-previs}
echo "task $SLURM_ARRAY_TASK_ID of $SLURM_ARRAY_TASK_COUNT on $(hostname): $("$previs" --gl-info | grep renderer)"
exec "$previs" replay "$@" --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --resume
