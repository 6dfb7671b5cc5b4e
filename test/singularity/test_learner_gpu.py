"""A CUDA learner on a cluster: submit.sh --learner-gpus asks Slurm for GPUs for the learner job
only, and train.sbatch gives only the learner's container the GPU (--nv).

This machine has neither GPUs nor a Slurm GRES configuration, so a real GPU request cannot be
scheduled here (test_slurm_training.py runs the CPU path on a real private cluster). These tests
check what the two scripts are responsible for: the sbatch options of each job, recorded by a
stand-in `sbatch` on PATH, and the container options of each role, recorded by the apptainer
stand-in of test_run_parallel.py.
"""

from __future__ import annotations

import os
import subprocess
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SUBMIT = REPO / "singularity" / "slurm" / "submit.sh"
SBATCH = REPO / "singularity" / "slurm" / "train.sbatch"
STANDIN = Path(__file__).with_name("runtime_standin")

FAKE_SBATCH = """#!/usr/bin/env bash
echo "$*" >> "$SBATCH_LOG"
echo "$((1000 + $(wc -l < "$SBATCH_LOG")))"
"""


def submit(tmp_path: Path, *extra: str) -> tuple[subprocess.CompletedProcess[str], list[str]]:
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir(exist_ok=True)
    fake = bin_dir / "sbatch"
    fake.write_text(FAKE_SBATCH)
    fake.chmod(0o755)
    log = tmp_path / "sbatch.log"
    env = {**os.environ, "PATH": f"{bin_dir}:{os.environ['PATH']}", "SBATCH_LOG": str(log),
           "ROS_JACKAL_EXT_NO_CONTAINER": "1"}
    proc = subprocess.run([str(SUBMIT), "--buffer", str(tmp_path / "buffer"), "--config",
                           str(REPO / "configs" / "td3_smoke.yaml"), *extra],
                          env=env, capture_output=True, text=True, timeout=60)
    calls = log.read_text().splitlines() if log.exists() else []
    return proc, calls


def test_learner_gpus_are_requested_for_the_learner_job_only(tmp_path: Path) -> None:
    proc, calls = submit(tmp_path, "--learner-gpus", "1")
    assert proc.returncode == 0, proc.stderr
    learner, actors = calls
    assert "--job-name=rje-learner" in learner
    assert "--gres=gpu:1" in learner
    assert "--export=ALL,ROS_JACKAL_EXT_LEARNER_GPU=1" in learner
    assert "--array=0-5" in actors
    assert "--gres" not in actors
    assert "LEARNER_GPU" not in actors


def test_without_learner_gpus_no_job_asks_for_one(tmp_path: Path) -> None:
    proc, calls = submit(tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert len(calls) == 2
    assert all("gres" not in call and "LEARNER_GPU" not in call for call in calls)


def test_a_bad_gpu_count_is_a_clear_error(tmp_path: Path) -> None:
    proc, calls = submit(tmp_path, "--learner-gpus", "two")
    assert proc.returncode == 2
    assert "--learner-gpus: expected a whole number, got 'two'" in proc.stderr
    assert calls == []


def role_options(tmp_path: Path, role: str) -> str:
    """The container options train.sbatch gives ``role`` with ROS_JACKAL_EXT_LEARNER_GPU=1."""
    image = tmp_path / "image.sif"
    image.write_bytes(b"stand-in image")
    log = tmp_path / f"{role}.standin"
    env = {**os.environ, "PATH": f"{STANDIN}:{os.environ['PATH']}", "STANDIN_LOG": str(log),
           "STANDIN_REPO": str(REPO), "ROS_JACKAL_EXT_IMAGE": str(image),
           "ROS_JACKAL_EXT_BUFFER": str(tmp_path / "buffer"), "ROS_JACKAL_EXT_LEARNER_GPU": "1"}
    env.pop("SLURM_ARRAY_TASK_ID", None)
    if role == "actor":
        env["SLURM_ARRAY_TASK_ID"] = "0"
    args = [] if role == "actor" else ["--config", str(tmp_path / "missing.yaml")]
    proc = subprocess.Popen([str(SBATCH), *args], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 30
        while not log.exists() and time.monotonic() < deadline:
            time.sleep(0.05)
    finally:  # the actor would wait for a learner's config; the learner fails on its own
        os.killpg(proc.pid, 9)
        proc.wait(timeout=10)
    _, app, options, _ = log.read_text().splitlines()[0].split("|")
    assert app == role
    return options


def test_only_the_learner_container_gets_the_gpu(tmp_path: Path) -> None:
    assert "--nv" in role_options(tmp_path, "learner").split()
    assert "--nv" not in role_options(tmp_path, "actor").split()
