# Model card of barn_400k_s1.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn/seed_1/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_400k_s1"
weights: "barn_400k_s1.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "fd7f7166a309e7281d4b395c72b1f8933681a1db8f74d69a87a536b0a29f8b1a"  # of the weights file
training:
  config: "configs/td3_barn.yaml"  # run config
  commit: "316c5947067eac74b8efca33843871a2a09d463f"  # git commit of the code that trained it
  seed: 1  # td3.seed
  env_steps: 400016  # env steps at the stop
  wall_time_s: 1088.0  # s of training
  success: 0.8967  # training success rate at the stop (stats window)
  collision: 0.1  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 30443
      wall_s: 60.4
    "0.8":
      env_steps: 164111
      wall_s: 487.2
    "0.9":
      env_steps: 292209
      wall_s: 807.0
    "0.95": null
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 7  # tasks with success
  success: 0.7  # successes / n_tasks
  success_ci95: [0.3968, 0.8922]  # Wilson 95 % interval
  mean_score: 70.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.3  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_barn.yaml seed 1: the BARN Challenge protocol's task in 200 challenge-like worlds; --model barn_400k_s1+dwa adds the DWA safety shield"
cast_max_action_error: 0.0  # normalised action units, vs fp32
