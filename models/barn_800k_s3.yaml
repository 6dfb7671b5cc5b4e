# Model card of barn_800k_s3.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn_800k/seed_3/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_800k_s3"
weights: "barn_800k_s3.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "5493057363cc4b739bc9dce85e26badf90d91cb9d65dee0c89a12173541848fd"  # of the weights file
training:
  config: "configs/td3_barn_800k.yaml"  # run config
  commit: "5f1b0222328f80641d5f684b8205db6e596afef7"  # git commit of the code that trained it
  seed: 3  # td3.seed
  env_steps: 800138  # env steps at the stop
  wall_time_s: 3911.2  # s of training
  success: 0.8933  # training success rate at the stop (stats window)
  collision: 0.1033  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 76999
      wall_s: 589.5
    "0.8":
      env_steps: 254120
      wall_s: 1744.3
    "0.9":
      env_steps: 471754
      wall_s: 2624.9
    "0.95": null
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
description: "td3_barn_800k.yaml seed 3; --model barn_800k_s3+dwa adds the DWA safety shield"
cast_max_action_error: 0.0  # normalised action units, vs fp32
