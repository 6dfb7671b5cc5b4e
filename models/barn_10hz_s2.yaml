# Model card of barn_10hz_s2.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn_10hz/seed_2/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_10hz_s2"
weights: "barn_10hz_s2.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "c0ee8c14d0b4f25bb577fc1cab2e2e1bfd3181fd9b0c80276a756bdbd0f62418"  # of the weights file
training:
  config: "configs/td3_barn_10hz.yaml"  # run config
  commit: "f273b0f5d63fe885522d1b197e421bec68e0a2c7"  # git commit of the code that trained it
  seed: 2  # td3.seed
  env_steps: 1200043  # env steps at the stop
  wall_time_s: 3643.1  # s of training
  success: 0.8867  # training success rate at the stop (stats window)
  collision: 0.1133  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 107341
      wall_s: 412.6
    "0.8":
      env_steps: 416648
      wall_s: 1521.7
    "0.9":
      env_steps: 611445
      wall_s: 2002.7
    "0.95": null
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 7  # tasks with success
  success: 0.7  # successes / n_tasks
  success_ci95: [0.3968, 0.8922]  # Wilson 95 % interval
  mean_score: 70.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.1  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
  cpu: "x86_64 AMD EPYC"  # CPU of the evaluation (exact checks need the same)
description: "td3_barn_10hz.yaml seed 2: td3_barn_800k.yaml deciding at 10 Hz (time_step 0.1 s, gamma 0.995, n_step 8, 1.2M steps); the BARN Challenge protocol's task in 200 challenge-like worlds"
cast_max_action_error: 0.0  # normalised action units, vs fp32
