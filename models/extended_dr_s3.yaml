# Model card of extended_dr_s3.safetensors, written by `ros_jackal_ext model card` from "runs/td3_extended_dr/seed_3/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "extended_dr_s3"
weights: "extended_dr_s3.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "ea2ce3cb0d98df7e1b46df8a7209c2c65d268fe08e5c57a55e980377b6a1a9cb"  # of the weights file
training:
  config: "configs/td3_extended_dr.yaml"  # run config
  commit: "b8c8daa8bde1f1f22a4b6a4f75978398c2ed6e15"  # git commit of the code that trained it
  seed: 3  # td3.seed
  env_steps: 400013  # env steps at the stop
  wall_time_s: 2217.4  # s of training
  success: 0.81  # training success rate at the stop (stats window)
  collision: 0.1267  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 104649
      wall_s: 553.0
    "0.8":
      env_steps: 245174
      wall_s: 1387.7
    "0.9": null
    "0.95": null
evaluation:
  paths: "configs/paths/race_thesis.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 6  # tasks with success
  success: 0.6  # successes / n_tasks
  success_ci95: [0.3127, 0.8318]  # Wilson 95 % interval
  mean_score: 60.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.4  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_extended_dr.yaml seed 3: the fast configuration trained under the realistic imperfection preset"
cast_max_action_error: 0.0  # normalised action units, vs fp32
