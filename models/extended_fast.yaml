# Model card of extended_fast.safetensors, written by `ros_jackal_ext model card` from "runs/td3_extended_fast/seed_3/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "extended_fast"
weights: "extended_fast.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "cc1518fff05296b5daf0d321bc5843826166fd84eb81fba0bd9d4801cb8df2e8"  # of the weights file
training:
  config: "configs/td3_extended_fast.yaml"  # run config
  commit: "bca1b40335438a763fd21662ee1bc189473ada8e"  # git commit of the code that trained it
  seed: 3  # td3.seed
  env_steps: 400023  # env steps at the stop
  wall_time_s: 798.0  # s of training
  success: 0.9167  # training success rate at the stop (stats window)
  collision: 0.0633  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 52354
      wall_s: 95.9
    "0.8":
      env_steps: 122524
      wall_s: 230.7
    "0.9":
      env_steps: 328491
      wall_s: 651.7
    "0.95": null
evaluation:
  paths: "configs/paths/race_thesis.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 8  # tasks with success
  success: 0.8  # successes / n_tasks
  success_ci95: [0.4902, 0.9433]  # Wilson 95 % interval
  mean_score: 80.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.1  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
description: "td3_extended_fast.yaml seed 3, the median of seeds 1-3 by success on heldout_worlds.yaml (its figures: the seed table in docs/evaluation.md, which scripts/make_results generates on the CPU it names)"
cast_max_action_error: 0.0  # normalised action units, vs fp32
