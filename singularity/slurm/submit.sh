#!/usr/bin/env bash
# Submit a training run to Slurm in one command: the learner job and the actor job array.
#
#   singularity/slurm/submit.sh --buffer DIR --config C [--actors N=6] [--array RANGE]
#       [--logdir DIR] [--image SIF] [--learner-cpus N=4] [--learner-gpus N=0] [--no-learner]
#       [-- LEARNER_ARGS...]          e.g. -- --max-steps 200000 --resume
#
# DIR must be on a filesystem every node shares. --array overrides the actor ids (default 0-(N-1));
# with --no-learner it adds actors to a running run ("scale the array": --no-learner --array 6-11).
# --learner-gpus N requests N GPUs (--gres=gpu:N) for the learner job only and gives its container
# the GPU (--nv); with td3.device auto or cuda the updates then run there. Actors stay CPU-only.
# Cluster specifics go through sbatch's own environment variables (SBATCH_PARTITION,
# SBATCH_ACCOUNT, SBATCH_TIMELIMIT, ...). ROS_JACKAL_EXT_NO_CONTAINER=1 runs this checkout's .venv
# instead of the image. Prints the two job ids ("learner <id>", "actors <id>").
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)
die() {
  echo "submit.sh: error: $*" >&2
  exit 2
}
usage() {
  sed -n '3,6p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

buffer="" config="" logdir="" image=${ROS_JACKAL_EXT_IMAGE:-}
actors=6 array="" learner_cpus=4 learner_gpus=0 learner=1
while (($#)); do
  case $1 in
    --buffer) buffer=${2:?--buffer needs a directory}; shift 2 ;;
    --config) config=${2:?--config needs a file}; shift 2 ;;
    --actors) actors=${2:?--actors needs a number}; shift 2 ;;
    --array) array=${2:?--array needs a range such as 0-5}; shift 2 ;;
    --logdir) logdir=${2:?--logdir needs a directory}; shift 2 ;;
    --image) image=${2:?--image needs a .sif file}; shift 2 ;;
    --learner-cpus) learner_cpus=${2:?--learner-cpus needs a number}; shift 2 ;;
    --learner-gpus) learner_gpus=${2:?--learner-gpus needs a number}; shift 2 ;;
    --no-learner) learner=0; shift ;;
    --) shift; break ;;
    -h | --help) usage ;;
    *) die "unknown option '$1' (see --help)" ;;
  esac
done
[[ -n $buffer ]] || die "--buffer: expected the shared buffer directory, got nothing"
if ! [[ $actors =~ ^[0-9]+$ ]] || ((actors == 0)); then
  die "--actors: expected a positive whole number, got '$actors'"
fi
[[ $learner_gpus =~ ^[0-9]+$ ]] ||
  die "--learner-gpus: expected a whole number, got '$learner_gpus'"
[[ -n $array ]] || array=0-$((actors - 1))
((learner == 0)) || [[ -n $config ]] || die "--config: expected the training config, got nothing"
command -v sbatch >/dev/null || die "sbatch is not on PATH (is this a Slurm login node?)"

mkdir -p "$buffer"
buffer=$(cd "$buffer" && pwd -P)
[[ -n $logdir ]] || logdir=$(dirname "$buffer")/logging
mkdir -p "$logdir/slurm"
logdir=$(cd "$logdir" && pwd -P)
export ROS_JACKAL_EXT_BUFFER=$buffer ROS_JACKAL_EXT_LOGDIR=$logdir
if [[ ${ROS_JACKAL_EXT_NO_CONTAINER:-0} == 1 ]]; then
  ROS_JACKAL_EXT_REPO=${ROS_JACKAL_EXT_REPO:-$(cd "$here/../.." && pwd -P)}
  export ROS_JACKAL_EXT_REPO
else
  [[ -f $image ]] ||
    die "--image: expected the .sif built from singularity/ros_jackal_ext.def, got '$image'"
  ROS_JACKAL_EXT_IMAGE=$(cd "$(dirname "$image")" && pwd -P)/$(basename "$image")
  export ROS_JACKAL_EXT_IMAGE
fi
if [[ -n $config && -f $config ]]; then
  config=$(cd "$(dirname "$config")" && pwd -P)/$(basename "$config")
fi

if ((learner)); then
  gpu=()
  if ((learner_gpus > 0)); then
    gpu=(--gres="gpu:$learner_gpus" --export="ALL,ROS_JACKAL_EXT_LEARNER_GPU=1")
  fi
  learner_id=$(sbatch --parsable --job-name=rje-learner --cpus-per-task="$learner_cpus" \
    "${gpu[@]}" --output="$logdir/slurm/learner-%j.out" "$here/train.sbatch" \
    --config "$config" "$@")
  echo "learner ${learner_id%%;*}"
fi
actors_id=$(sbatch --parsable --job-name=rje-actor --array="$array" \
  --output="$logdir/slurm/actor-%A_%a.out" "$here/train.sbatch")
echo "actors ${actors_id%%;*}"
echo "watch: squeue -u ${USER:-$(id -un)}; tensorboard --logdir $logdir" >&2
