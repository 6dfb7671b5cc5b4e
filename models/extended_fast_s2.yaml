# Model card of extended_fast_s2.safetensors, written by `ros_jackal_ext model card` from "runs/td3_extended_fast/seed_2/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "extended_fast_s2"
weights: "extended_fast_s2.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "6fea6a78455eee79a1272d4f8f1f798beed5b59a9bf3aa97291c5a7f31237d1d"  # of the weights file
training:
  config: "configs/td3_extended_fast.yaml"  # run config
  commit: "bca1b40335438a763fd21662ee1bc189473ada8e"  # git commit of the code that trained it
  seed: 2  # td3.seed
  env_steps: 400010  # env steps at the stop
  wall_time_s: 822.6  # s of training
  success: 0.88  # training success rate at the stop (stats window)
  collision: 0.0867  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 42239
      wall_s: 79.0
    "0.8":
      env_steps: 96593
      wall_s: 191.7
    "0.9":
      env_steps: 198369
      wall_s: 408.5
    "0.95": null
evaluation:
  paths: "configs/paths/race_thesis.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 6  # tasks with success
  success: 0.6  # successes / n_tasks
  success_ci95: [0.3127, 0.8318]  # Wilson 95 % interval
  mean_score: 60.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.3  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_extended_fast.yaml seed 2 (a seed of the study; extended_fast is seed 3, the median by held-out success)"
cast_max_action_error: 0.0  # normalised action units, vs fp32
