# Model card of dynamic_s2.safetensors, written by `ros_jackal_ext model card` from "runs/td3_dynamic/seed_2/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "dynamic_s2"
weights: "dynamic_s2.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "d7829d6021616124181c78ce26a841e441a289e08adec6fc7e708de1ec191d19"  # of the weights file
training:
  config: "configs/td3_dynamic.yaml"  # run config
  commit: "b9d8730ea7c68241493a28f028170fcb800d26d2"  # git commit of the code that trained it
  seed: 2  # td3.seed
  env_steps: 400023  # env steps at the stop
  wall_time_s: 1939.4  # s of training
  success: 0.8033  # training success rate at the stop (stats window)
  collision: 0.1667  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 51091
      wall_s: 215.4
    "0.8":
      env_steps: 271240
      wall_s: 1380.2
    "0.9": null
    "0.95": null
evaluation:
  paths: "configs/paths/race_thesis.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 8  # tasks with success
  success: 0.8  # successes / n_tasks
  success_ci95: [0.4902, 0.9433]  # Wilson 95 % interval
  mean_score: 78.29  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.5  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_dynamic.yaml seed 2: the fast configuration on the extended task with 4-12 moving obstacles"
cast_max_action_error: 0.0  # normalised action units, vs fp32
