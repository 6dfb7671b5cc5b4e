#!/usr/bin/env bash
# One learner container and N actor containers on this machine, sharing one buffer directory.
#
#   singularity/run_parallel.sh IMAGE BUFFER_DIR [N_ACTORS=6] [-- LEARNER_ARGS...]
#
# LEARNER_ARGS default to `--config $CONFIG`, CONFIG to the image's configs/td3_extended.yaml; the
# learner also gets `--buffer BUFFER_DIR --logdir $LOGDIR` (LOGDIR defaults to ./logging).
# Each actor gets its own network, PID and IPC namespace (-n --network=none -p -i, as upstream
# ros_jackal does), so an actor on the ROS backend can run its own roscore on port 11311. The buffer
# directory is bind-mounted at the same path in every container and is their only channel.
# Ctrl-C (or SIGTERM) stops every container; when the learner finishes it writes stop.json and the
# actors exit by themselves (any still running after ACTOR_GRACE_S seconds are stopped).
# Container output: $LOGDIR/containers/{learner,actor_K}.log. Works with apptainer or singularity.
# LEARNER_GPU=1 gives the learner container the host's NVIDIA GPU (`--nv`) for a CUDA learner
# (td3.device auto or cuda); actors never get it, they run on the CPU.
set -euo pipefail

usage() {
  echo "usage: $0 IMAGE BUFFER_DIR [N_ACTORS=6] [-- LEARNER_ARGS...]" >&2
  exit 2
}
die() {
  echo "run_parallel.sh: error: $*" >&2
  exit 2
}

(($# >= 2)) || usage
image=$1
buffer=$2
shift 2
n_actors=6
if (($# > 0)) && [[ $1 != -- ]]; then
  n_actors=$1
  shift
fi
if (($# > 0)); then
  [[ $1 == -- ]] || usage
  shift
fi
learner_args=("$@")
default_config=/opt/ros_jackal_ext/configs/td3_extended.yaml
((${#learner_args[@]})) || learner_args=(--config "${CONFIG:-$default_config}")

[[ $n_actors =~ ^[0-9]+$ ]] || die "N_ACTORS: expected a whole number, got '$n_actors'"
[[ -f $image ]] || die "IMAGE: expected an image file (build it: docs/cluster.md), got '$image'"
runtime=""
for candidate in apptainer singularity; do
  if command -v "$candidate" >/dev/null 2>&1; then
    runtime=$candidate
    break
  fi
done
[[ -n $runtime ]] || die "neither apptainer nor singularity is on PATH (install Apptainer >= 1.1)"

mkdir -p "$buffer"
buffer=$(cd "$buffer" && pwd -P)
logdir=${LOGDIR:-$PWD/logging}
mkdir -p "$logdir/containers"
logdir=$(cd "$logdir" && pwd -P)

pids=()
stop_all() {  # SIGTERM (the learner checkpoints, actors drop a partial episode), SIGKILL if stuck
  local pid deadline=$((SECONDS + ${STOP_GRACE_S:-30}))
  for pid in "${pids[@]}"; do
    kill -TERM "$pid" 2>/dev/null || true
  done
  for pid in "${pids[@]}"; do
    while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do
      sleep 0.2
    done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
}
on_signal() {
  trap - INT TERM
  echo "[run_parallel] $1: stopping ${#pids[@]} containers" >&2
  stop_all
  exit "$2"
}
trap 'on_signal SIGINT 130' INT
trap 'on_signal SIGTERM 143' TERM

gpu=()
[[ ${LEARNER_GPU:-0} != 1 ]] || gpu=(--nv)
echo "[run_parallel] $runtime: learner${gpu:+ (GPU)} + $n_actors actors, buffer $buffer," \
  "logs $logdir/containers"
"$runtime" run "${gpu[@]}" -B "$buffer" -B "$logdir" --app learner "$image" \
  "${learner_args[@]}" --buffer "$buffer" --logdir "$logdir" \
  > >(tee "$logdir/containers/learner.log") 2>&1 &
learner_pid=$!
pids+=("$learner_pid")
for ((id = 0; id < n_actors; id++)); do
  "$runtime" run -n --network=none -p -i -B "$buffer" --app actor "$image" \
    --buffer "$buffer" --id "$id" > "$logdir/containers/actor_$id.log" 2>&1 &
  pids+=("$!")
done

learner_status=0
wait "$learner_pid" || learner_status=$?
grace=${ACTOR_GRACE_S:-60}
((learner_status == 0)) || grace=0  # a failed learner never writes stop.json
echo "[run_parallel] learner exited with status $learner_status; stopping the actors" >&2
deadline=$((SECONDS + grace))
for pid in "${pids[@]:1}"; do
  while kill -0 "$pid" 2>/dev/null && ((SECONDS < deadline)); do
    sleep 1
  done
done
stop_all
exit "$learner_status"
