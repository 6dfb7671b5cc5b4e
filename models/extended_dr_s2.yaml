# Model card of extended_dr_s2.safetensors, written by `ros_jackal_ext model card` from "runs/td3_extended_dr/seed_2/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "extended_dr_s2"
weights: "extended_dr_s2.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "0a716b12769be072d5a07fd59770d2ba1358ed950de0965fb0d8cd04cca75fbc"  # of the weights file
training:
  config: "configs/td3_extended_dr.yaml"  # run config
  commit: "b9d8730ea7c68241493a28f028170fcb800d26d2"  # git commit of the code that trained it
  seed: 2  # td3.seed
  env_steps: 400286  # env steps at the stop
  wall_time_s: 1884.1  # s of training
  success: 0.82  # training success rate at the stop (stats window)
  collision: 0.1267  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 56162
      wall_s: 248.4
    "0.8":
      env_steps: 226149
      wall_s: 1180.3
    "0.9": null
    "0.95": null
evaluation:
  paths: "configs/paths/race_thesis.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 8  # tasks with success
  success: 0.8  # successes / n_tasks
  success_ci95: [0.4902, 0.9433]  # Wilson 95 % interval
  mean_score: 78.03  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.1  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_extended_dr.yaml seed 2: the fast configuration trained under the realistic imperfection preset"
cast_max_action_error: 0.0  # normalised action units, vs fp32
