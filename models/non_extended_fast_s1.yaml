# Model card of non_extended_fast_s1.safetensors, written by `ros_jackal_ext model card` from "runs/td3_non_extended_fast/seed_1/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "non_extended_fast_s1"
weights: "non_extended_fast_s1.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "36927d1fce1fb8ed8d9bfb13cc8fd72024c208496a7328c411160949c8c5a058"  # of the weights file
training:
  config: "configs/td3_non_extended_fast.yaml"  # run config
  commit: "6c76ba85dd30edf25f108ad437a041927cb54b44"  # git commit of the code that trained it
  seed: 1  # td3.seed
  env_steps: 400001  # env steps at the stop
  wall_time_s: 3637.4  # s of training
  success: 0.9967  # training success rate at the stop (stats window)
  collision: 0.0033  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 31043
      wall_s: 181.6
    "0.8":
      env_steps: 43845
      wall_s: 265.5
    "0.9":
      env_steps: 81547
      wall_s: 563.2
    "0.95":
      env_steps: 96525
      wall_s: 790.4
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 8  # tasks with success
  success: 0.8  # successes / n_tasks
  success_ci95: [0.4902, 0.9433]  # Wilson 95 % interval
  mean_score: 80.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.2  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
  cpu: "x86_64 AMD EPYC"  # CPU of the evaluation (exact checks need the same)
description: "td3_non_extended_fast.yaml seed 1"
cast_max_action_error: 0.0  # normalised action units, vs fp32
