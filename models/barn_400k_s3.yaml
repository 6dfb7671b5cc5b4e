# Model card of barn_400k_s3.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn/seed_3/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_400k_s3"
weights: "barn_400k_s3.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "a6819bcb167263d3067336bd900329815f2acf7b3bcd6fbee23e1969adea6182"  # of the weights file
training:
  config: "configs/td3_barn.yaml"  # run config
  commit: "b8c8daa8bde1f1f22a4b6a4f75978398c2ed6e15"  # git commit of the code that trained it
  seed: 3  # td3.seed
  env_steps: 400007  # env steps at the stop
  wall_time_s: 2182.4  # s of training
  success: 0.88  # training success rate at the stop (stats window)
  collision: 0.12  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 52112
      wall_s: 303.3
    "0.8":
      env_steps: 178183
      wall_s: 1045.1
    "0.9":
      env_steps: 382793
      wall_s: 2097.3
    "0.95": null
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 9  # tasks with success
  success: 0.9  # successes / n_tasks
  success_ci95: [0.5958, 0.9821]  # Wilson 95 % interval
  mean_score: 88.86  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.2  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_barn.yaml seed 3: the BARN Challenge protocol's task in 200 challenge-like worlds; --model barn_400k_s3+dwa adds the DWA safety shield"
cast_max_action_error: 0.0  # normalised action units, vs fp32
