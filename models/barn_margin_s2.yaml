# Model card of barn_margin_s2.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn_margin/seed_2/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_margin_s2"
weights: "barn_margin_s2.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "d2099d68ad0a234a98030159146a2b3a43305d72ca2e798d00f6422dedbf7f6d"  # of the weights file
training:
  config: "configs/td3_barn_margin.yaml"  # run config
  commit: "21644013f24f9f292d4f8f219c41b099e0c055ab"  # git commit of the code that trained it
  seed: 2  # td3.seed
  env_steps: 800016  # env steps at the stop
  wall_time_s: 2896.3  # s of training
  success: 0.8867  # training success rate at the stop (stats window)
  collision: 0.06  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 52951
      wall_s: 209.0
    "0.8":
      env_steps: 295313
      wall_s: 1147.5
    "0.9":
      env_steps: 725644
      wall_s: 2658.3
    "0.95": null
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 10  # tasks with success
  success: 1.0  # successes / n_tasks
  success_ci95: [0.7225, 1.0]  # Wilson 95 % interval
  mean_score: 97.27  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.1  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
  cpu: "x86_64 AMD EPYC"  # CPU of the evaluation (exact checks need the same)
description: "td3_barn_margin.yaml seed 2: td3_barn_800k.yaml with a 5 cm safety margin in training (a return that close to the footprint ends the episode as a contact); a BARN variant that did not replace barn"
cast_max_action_error: 0.0  # normalised action units, vs fp32
