# Model card of extended_fast_s1.safetensors, written by `ros_jackal_ext model card` from "runs/td3_extended_fast/seed_1/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "extended_fast_s1"
weights: "extended_fast_s1.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "499edd70a0a1ae9017180f6ac47cbe4282dc0e3573a254b84cad7972094c2915"  # of the weights file
training:
  config: "configs/td3_extended_fast.yaml"  # run config
  commit: "bca1b40335438a763fd21662ee1bc189473ada8e"  # git commit of the code that trained it
  seed: 1  # td3.seed
  env_steps: 400395  # env steps at the stop
  wall_time_s: 800.5  # s of training
  success: 0.91  # training success rate at the stop (stats window)
  collision: 0.0567  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 47314
      wall_s: 90.6
    "0.8":
      env_steps: 95577
      wall_s: 187.7
    "0.9":
      env_steps: 201971
      wall_s: 399.9
    "0.95": null
evaluation:
  paths: "configs/paths/race_thesis.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 8  # tasks with success
  success: 0.8  # successes / n_tasks
  success_ci95: [0.4902, 0.9433]  # Wilson 95 % interval
  mean_score: 76.46  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.6  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_extended_fast.yaml seed 1 (a seed of the study; extended_fast is seed 3, the median by held-out success)"
cast_max_action_error: 0.0  # normalised action units, vs fp32
