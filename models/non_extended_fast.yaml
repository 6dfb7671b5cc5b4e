# Model card of non_extended_fast.safetensors, written by `ros_jackal_ext model card` from "runs/td3_non_extended_fast/seed_2/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "non_extended_fast"
weights: "non_extended_fast.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "8b1378764ab01c0cf32973397295a410c6c22864dfa659b002017e9946f1acd7"  # of the weights file
training:
  config: "configs/td3_non_extended_fast.yaml"  # run config
  commit: "6c76ba85dd30edf25f108ad437a041927cb54b44"  # git commit of the code that trained it
  seed: 2  # td3.seed
  env_steps: 400003  # env steps at the stop
  wall_time_s: 4110.1  # s of training
  success: 0.98  # training success rate at the stop (stats window)
  collision: 0.02  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 37577
      wall_s: 433.1
    "0.8":
      env_steps: 72104
      wall_s: 834.1
    "0.9":
      env_steps: 110264
      wall_s: 1258.4
    "0.95":
      env_steps: 168544
      wall_s: 1760.9
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 10  # tasks with success
  success: 1.0  # successes / n_tasks
  success_ci95: [0.7225, 1.0]  # Wilson 95 % interval
  mean_score: 100.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.0  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
  cpu: "x86_64 AMD EPYC"  # CPU of the evaluation (exact checks need the same)
description: "td3_non_extended_fast.yaml seed 2, the median of seeds 1-3 by held-out success (47/100 on heldout_worlds.yaml; seeds 33, 47, 55)"
cast_max_action_error: 0.0  # normalised action units, vs fp32
