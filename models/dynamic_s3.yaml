# Model card of dynamic_s3.safetensors, written by `ros_jackal_ext model card` from "runs/td3_dynamic/seed_3/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "dynamic_s3"
weights: "dynamic_s3.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "86bf9160f3cf0d682dcbf23fd0f053153c987952caea5a4adb692b3e7b56f1a9"  # of the weights file
training:
  config: "configs/td3_dynamic.yaml"  # run config
  commit: "b8c8daa8bde1f1f22a4b6a4f75978398c2ed6e15"  # git commit of the code that trained it
  seed: 3  # td3.seed
  env_steps: 400410  # env steps at the stop
  wall_time_s: 2254.4  # s of training
  success: 0.82  # training success rate at the stop (stats window)
  collision: 0.15  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 81678
      wall_s: 397.7
    "0.8":
      env_steps: 300879
      wall_s: 1713.2
    "0.9": null
    "0.95": null
evaluation:
  paths: "configs/paths/race_thesis.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 8  # tasks with success
  success: 0.8  # successes / n_tasks
  success_ci95: [0.4902, 0.9433]  # Wilson 95 % interval
  mean_score: 80.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.0  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_dynamic.yaml seed 3: the fast configuration on the extended task with 4-12 moving obstacles"
cast_max_action_error: 0.0  # normalised action units, vs fp32
