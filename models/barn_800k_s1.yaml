# Model card of barn_800k_s1.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn_800k/seed_1/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_800k_s1"
weights: "barn_800k_s1.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "a41ad07c1a770486dc337614e65e4d8b68dc8389def69a09215629c90b87ce49"  # of the weights file
training:
  config: "configs/td3_barn_800k.yaml"  # run config
  commit: "a64c8c1ebfd0bfddf609f98c9630543bf3f2ad26"  # git commit of the code that trained it
  seed: 1  # td3.seed
  env_steps: 800018  # env steps at the stop
  wall_time_s: 3195.5  # s of training
  success: 0.9333  # training success rate at the stop (stats window)
  collision: 0.0667  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 25587
      wall_s: 57.2
    "0.8":
      env_steps: 158051
      wall_s: 377.4
    "0.9":
      env_steps: 418698
      wall_s: 1006.4
    "0.95": null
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
description: "td3_barn_800k.yaml seed 1 (trained as td3_barn.yaml --max-steps 800000, the same config); --model barn_800k_s1+dwa adds the DWA safety shield"
cast_max_action_error: 0.0  # normalised action units, vs fp32
