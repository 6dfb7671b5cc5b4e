# Model card of barn_800k_s2.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn_800k/seed_2/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn_800k_s2"
weights: "barn_800k_s2.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "489841326466629ad81d3a624b3a82acaa57794a6c8d8917f3eb39f2db0e785e"  # of the weights file
training:
  config: "configs/td3_barn_800k.yaml"  # run config
  commit: "a64c8c1ebfd0bfddf609f98c9630543bf3f2ad26"  # git commit of the code that trained it
  seed: 2  # td3.seed
  env_steps: 800006  # env steps at the stop
  wall_time_s: 3159.3  # s of training
  success: 0.95  # training success rate at the stop (stats window)
  collision: 0.05  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 86142
      wall_s: 204.3
    "0.8":
      env_steps: 207817
      wall_s: 474.1
    "0.9":
      env_steps: 310566
      wall_s: 698.8
    "0.95":
      env_steps: 630667
      wall_s: 1735.4
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 10  # tasks with success
  success: 1.0  # successes / n_tasks
  success_ci95: [0.7225, 1.0]  # Wilson 95 % interval
  mean_score: 100.0  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.0  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
  cpu: "x86_64 AMD EPYC"  # CPU of the evaluation (exact checks need the same)
description: "td3_barn_800k.yaml seed 2 (trained as td3_barn.yaml --max-steps 800000, the same config): the BARN Challenge protocol's task in 200 challenge-like worlds, 800k steps; shipped as barn until 2026-12-21"
cast_max_action_error: 0.0  # normalised action units, vs fp32
