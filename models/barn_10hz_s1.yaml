# Model card of barn_10hz_s1.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn_10hz/seed_1/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_10hz_s1"
weights: "barn_10hz_s1.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "0d2357bf065a32d23f3ebb520f4fbe9953b0e3e61bf74a8e06007c1b7466a7fa"  # of the weights file
training:
  config: "configs/td3_barn_10hz.yaml"  # run config
  commit: "f273b0f5d63fe885522d1b197e421bec68e0a2c7"  # git commit of the code that trained it
  seed: 1  # td3.seed
  env_steps: 1200045  # env steps at the stop
  wall_time_s: 3643.5  # s of training
  success: 0.8967  # training success rate at the stop (stats window)
  collision: 0.1033  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 67813
      wall_s: 163.4
    "0.8":
      env_steps: 151638
      wall_s: 671.9
    "0.9":
      env_steps: 519566
      wall_s: 1766.3
    "0.95":
      env_steps: 1036572
      wall_s: 3141.8
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 9  # tasks with success
  success: 0.9  # successes / n_tasks
  success_ci95: [0.5958, 0.9821]  # Wilson 95 % interval
  mean_score: 87.62  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.3  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
  cpu: "x86_64 AMD EPYC"  # CPU of the evaluation (exact checks need the same)
description: "td3_barn_10hz.yaml seed 1: td3_barn_800k.yaml deciding at 10 Hz (time_step 0.1 s, gamma 0.995, n_step 8, 1.2M steps); the BARN Challenge protocol's task in 200 challenge-like worlds"
cast_max_action_error: 0.0  # normalised action units, vs fp32
