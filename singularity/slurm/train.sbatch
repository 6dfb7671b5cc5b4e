#!/usr/bin/env bash
# One ros_jackal_ext training role as a Slurm job; singularity/slurm/submit.sh submits both roles.
#   learner:  sbatch train.sbatch [LEARNER_ARGS...]               (e.g. --config C --max-steps N)
#   actors:   sbatch --array=0-5 train.sbatch [ACTOR_ARGS...]     (array task K is actor K)
# The role is the array: a plain job is the learner, an array task an actor. The two depend on each
# other only through the buffer directory on the shared filesystem (actors wait for its
# config.yaml; the learner's stop.json ends them), so either can start, stop or requeue first.
#
# Environment (sbatch exports the submitting shell's by default):
#   ROS_JACKAL_EXT_BUFFER        the buffer directory, on a filesystem every node shares (required)
#   ROS_JACKAL_EXT_LOGDIR        learner: TensorBoard/checkpoint folder (default: BUFFER/../logging)
#   ROS_JACKAL_EXT_IMAGE         the .sif built from singularity/ros_jackal_ext.def
#   ROS_JACKAL_EXT_NO_CONTAINER  1: run the host's ros_jackal_ext (ROS_JACKAL_EXT_REPO/.venv if set,
#                                else PATH) instead of the container (clusters without apptainer)
#   ROS_JACKAL_EXT_CONTAINER_ARGS  extra `apptainer run` options, e.g. "-B /scratch"
#   ROS_JACKAL_EXT_LEARNER_GPU   1: the learner container gets the node's NVIDIA GPU (--nv) for a
#                                CUDA learner (td3.device auto|cuda); submit.sh --learner-gpus sets
#                                it, with a GPU request, for the learner job only
#
# Preemption and requeue: the job is requeueable; on SIGTERM (scancel, preemption, requeue) the
# command gets SIGTERM and the script waits for it to exit cleanly. Slurm's warning signal before
# the time limit (USR1) requeues the task itself, so long runs outlive the partition's limit. A
# requeued actor rejoins with the same id (its sequence numbers continue from the buffer); a
# requeued learner restarts with --resume from its last checkpoint.
#SBATCH --job-name=ros_jackal_ext
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --signal=B:USR1@120
#SBATCH --cpus-per-task=1
set -euo pipefail

die() {
  echo "train.sbatch: error: $*" >&2
  exit 2
}

buffer=${ROS_JACKAL_EXT_BUFFER:-}
[[ -n $buffer ]] || die "ROS_JACKAL_EXT_BUFFER: expected the shared buffer directory, got nothing"
mkdir -p "$buffer"
buffer=$(cd "$buffer" && pwd -P)

if [[ -n ${SLURM_ARRAY_TASK_ID:-} ]]; then
  role=actor
  role_args=(--buffer "$buffer" --id "$SLURM_ARRAY_TASK_ID")
  isolation=(-n --network=none -p -i)  # own roscore per actor, as upstream
else
  role=learner
  logdir=${ROS_JACKAL_EXT_LOGDIR:-$(dirname "$buffer")/logging}
  mkdir -p "$logdir"
  role_args=(--buffer "$buffer" --logdir "$logdir")
  if ((${SLURM_RESTART_COUNT:-0} > 0)) && [[ " $* " != *" --resume "* ]]; then
    role_args+=(--resume)  # requeued or preempted: continue from the last checkpoint
  fi
  isolation=()
fi

if [[ ${ROS_JACKAL_EXT_NO_CONTAINER:-0} == 1 ]]; then
  exe=ros_jackal_ext
  if [[ -n ${ROS_JACKAL_EXT_REPO:-} ]]; then
    exe=$ROS_JACKAL_EXT_REPO/.venv/bin/ros_jackal_ext
  fi
  command -v "$exe" >/dev/null || die "no-container mode: '$exe' is not executable (run ./setup.sh)"
  cmd=("$exe" "$role")
else
  image=${ROS_JACKAL_EXT_IMAGE:-}
  [[ -f $image ]] || die "ROS_JACKAL_EXT_IMAGE: expected the .sif file, got '$image'"
  runtime=$(command -v apptainer || command -v singularity) ||
    die "neither apptainer nor singularity is on PATH (ROS_JACKAL_EXT_NO_CONTAINER=1 runs without)"
  read -r -a extra <<<"${ROS_JACKAL_EXT_CONTAINER_ARGS:-}"
  binds=(-B "$buffer")
  [[ $role == actor ]] || binds+=(-B "$logdir")
  if [[ $role == learner && ${ROS_JACKAL_EXT_LEARNER_GPU:-0} == 1 ]]; then
    binds+=(--nv)  # actors stay on the CPU: only the learner sees the GPU
  fi
  cmd=("$runtime" run "${isolation[@]}" "${binds[@]}" "${extra[@]}" --app "$role" "$image")
fi

child=""
forward_term() {
  echo "[train.sbatch] SIGTERM: stopping the $role" >&2
  [[ -z $child ]] || kill -TERM "$child" 2>/dev/null || true
}
requeue_before_limit() {
  # An array task's own SLURM_JOB_ID can equal the array's id, which would requeue every task.
  local job=$SLURM_JOB_ID
  [[ -z ${SLURM_ARRAY_TASK_ID:-} ]] || job=${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}
  echo "[train.sbatch] time limit near: requeueing job $job" >&2
  scontrol requeue "$job"  # Slurm then sends SIGTERM, handled above
}
trap forward_term TERM
trap requeue_before_limit USR1

argv=("${cmd[@]}" "$@" "${role_args[@]}")
echo "[train.sbatch] job ${SLURM_JOB_ID:-?} on $(hostname -s)," \
  "restart ${SLURM_RESTART_COUNT:-0}: ${argv[*]}"
"${argv[@]}" &
child=$!
status=0
# A trapped signal interrupts `wait`; wait again until the command itself has exited.
while true; do
  wait "$child" && status=0 || status=$?
  kill -0 "$child" 2>/dev/null || break
done
echo "[train.sbatch] $role exited with status $status"
exit "$status"
