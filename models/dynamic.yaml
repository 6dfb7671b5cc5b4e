# Model card of dynamic.safetensors, written by `ros_jackal_ext model card` from "runs/td3_dynamic/seed_1/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "dynamic"
weights: "dynamic.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "3968827bb135281dd6ab918a0c1c735ca050bea7dff7bcd85d600119c296f3e5"  # of the weights file
training:
  config: "configs/td3_dynamic.yaml"  # run config
  commit: "0b8a0f73f9d64fd4a2ee12c6539ccf862c7c6949"  # git commit of the code that trained it
  seed: 1  # td3.seed
  env_steps: 400212  # env steps at the stop
  wall_time_s: 2563.2  # s of training
  success: 0.76  # training success rate at the stop (stats window)
  collision: 0.2233  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 84852
      wall_s: 405.9
    "0.8":
      env_steps: 270597
      wall_s: 1597.5
    "0.9": null
    "0.95": null
evaluation:
  paths: "configs/paths/race_thesis.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 7  # tasks with success
  success: 0.7  # successes / n_tasks
  success_ci95: [0.3968, 0.8922]  # Wilson 95 % interval
  mean_score: 70.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.5  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_dynamic.yaml seed 1: the fast configuration on the extended task with 4-12 moving obstacles"
cast_max_action_error: 0.0  # normalised action units, vs fp32
