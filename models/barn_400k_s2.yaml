# Model card of barn_400k_s2.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn/seed_2/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_400k_s2"
weights: "barn_400k_s2.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "3f21594a2640c83249987842be145699ed53875821051b3b933e352d2e89cfb9"  # of the weights file
training:
  config: "configs/td3_barn.yaml"  # run config
  commit: "b8c8daa8bde1f1f22a4b6a4f75978398c2ed6e15"  # git commit of the code that trained it
  seed: 2  # td3.seed
  env_steps: 400004  # env steps at the stop
  wall_time_s: 2035.2  # s of training
  success: 0.85  # training success rate at the stop (stats window)
  collision: 0.1467  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 77385
      wall_s: 317.8
    "0.8":
      env_steps: 167775
      wall_s: 589.5
    "0.9":
      env_steps: 322007
      wall_s: 1777.2
    "0.95": null
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 10  # tasks with success
  success: 1.0  # successes / n_tasks
  success_ci95: [0.7225, 1.0]  # Wilson 95 % interval
  mean_score: 98.9  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.1  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_barn.yaml seed 2: the BARN Challenge protocol's task in 200 challenge-like worlds; --model barn_400k_s2+dwa adds the DWA safety shield"
cast_max_action_error: 0.0  # normalised action units, vs fp32
