# Model card of non_extended_fast_s3.safetensors, written by `ros_jackal_ext model card` from "runs/td3_non_extended_fast/seed_3/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "non_extended_fast_s3"
weights: "non_extended_fast_s3.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "b8860ee552fa6b48e000a714a001ce13b0dec13099ceac70c35498b34f2089cb"  # of the weights file
training:
  config: "configs/td3_non_extended_fast.yaml"  # run config
  commit: "6c76ba85dd30edf25f108ad437a041927cb54b44"  # git commit of the code that trained it
  seed: 3  # td3.seed
  env_steps: 400011  # env steps at the stop
  wall_time_s: 2714.5  # s of training
  success: 0.98  # training success rate at the stop (stats window)
  collision: 0.02  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 35285
      wall_s: 412.9
    "0.8":
      env_steps: 51392
      wall_s: 612.2
    "0.9":
      env_steps: 93982
      wall_s: 1129.3
    "0.95":
      env_steps: 166878
      wall_s: 1748.4
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 9  # tasks with success
  success: 0.9  # successes / n_tasks
  success_ci95: [0.5958, 0.9821]  # Wilson 95 % interval
  mean_score: 90.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.1  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
  cpu: "x86_64 AMD EPYC"  # CPU of the evaluation (exact checks need the same)
description: "td3_non_extended_fast.yaml seed 3"
cast_max_action_error: 0.0  # normalised action units, vs fp32
