# Model card of barn_capped.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn_capped/seed_1/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_capped"
weights: "barn_capped.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "d9a9e3a75d79ef95d4f16a31a03d90fd3e32f3a44106eeaf85944fbdb559189e"  # of the weights file
training:
  config: "configs/td3_barn_capped.yaml"  # run config
  commit: "1dc0bb7cb570e3024edfd147bf874f4abc8e777a"  # git commit of the code that trained it
  seed: 1  # td3.seed
  env_steps: 400040  # env steps at the stop
  wall_time_s: 4110.8  # s of training
  success: 0.8567  # training success rate at the stop (stats window)
  collision: 0.13  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 88031
      wall_s: 997.9
    "0.8":
      env_steps: 215941
      wall_s: 1911.5
    "0.9":
      env_steps: 391058
      wall_s: 3991.0
    "0.95": null
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 9  # tasks with success
  success: 0.9  # successes / n_tasks
  success_ci95: [0.5958, 0.9821]  # Wilson 95 % interval
  mean_score: 90.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.1  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
  cpu: "x86_64 AMD EPYC"  # CPU of the evaluation (exact checks need the same)
description: "td3_barn_capped.yaml seed 1 (max_v 1.2 m/s): BARN worlds 0-49 0.92 success / 0.453 metric, tied with barn (seed 3) on success and below it on metric, so barn stays the shipped BARN model"
cast_max_action_error: 0.0  # normalised action units, vs fp32
