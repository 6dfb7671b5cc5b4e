# Model card of extended_dr.safetensors, written by `ros_jackal_ext model card` from "runs/td3_extended_dr/seed_1/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "extended_dr"
weights: "extended_dr.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "2ff3a6e370f900ba7b0507c71e42a69ea9a9f3f945f99771b162e40adc0d9324"  # of the weights file
training:
  config: "configs/td3_extended_dr.yaml"  # run config
  commit: "96b83b8d65438ffd47f3f9dce031e1f0c97348f5"  # git commit of the code that trained it
  seed: 1  # td3.seed
  env_steps: 400044  # env steps at the stop
  wall_time_s: 1864.8  # s of training
  success: 0.8033  # training success rate at the stop (stats window)
  collision: 0.1633  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 66506
      wall_s: 159.7
    "0.8":
      env_steps: 289796
      wall_s: 1133.0
    "0.9": null
    "0.95": null
evaluation:
  paths: "configs/paths/race_thesis.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 7  # tasks with success
  success: 0.7  # successes / n_tasks
  success_ci95: [0.3968, 0.8922]  # Wilson 95 % interval
  mean_score: 68.19  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.3  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_extended_dr.yaml seed 1: the fast configuration trained under the realistic imperfection preset"
cast_max_action_error: 0.0  # normalised action units, vs fp32
