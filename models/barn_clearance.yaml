# Model card of barn_clearance.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn_clearance/seed_1/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_clearance"
weights: "barn_clearance.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "8806d78edd6eb0281366b9d61b2365471d63f2c90ac662fa069d71e772ee7146"  # of the weights file
training:
  config: "configs/td3_barn_clearance.yaml"  # run config
  commit: "5f1b0222328f80641d5f684b8205db6e596afef7"  # git commit of the code that trained it
  seed: 1  # td3.seed
  env_steps: 800014  # env steps at the stop
  wall_time_s: 3967.6  # s of training
  success: 0.9167  # training success rate at the stop (stats window)
  collision: 0.0833  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 24272
      wall_s: 155.9
    "0.8":
      env_steps: 157973
      wall_s: 1298.1
    "0.9":
      env_steps: 379856
      wall_s: 2305.7
    "0.95":
      env_steps: 643195
      wall_s: 3341.8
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
description: "td3_barn_clearance.yaml seed 1: td3_barn_800k.yaml plus the reward's clearance term (-1 at the sensor, 0 beyond 0.35 m); a BARN variant that did not replace barn"
cast_max_action_error: 0.0  # normalised action units, vs fp32
