#!/usr/bin/env bash
# Encodes the frames of every render task into one video, once they all succeeded
# (deploy/slurm/submit.sh submits it with --dependency=afterok on the render array):
#   sbatch --dependency=afterok:ARRAY_JOB merge.sbatch SHOW --merge DIR --video FILE.mp4 --fps F [--from ..] [--to ..] [--hold ..]
# previs checks that every frame of the sequence is in DIR before ffmpeg sees any; it renders
# nothing. ffmpeg must be on the node that runs this.
#SBATCH --job-name=previs-merge
#SBATCH --cpus-per-task=2
#SBATCH --output=previs-merge-%j.out
set -euo pipefail
exec "${PREVIS:-previs}" replay "$@"
