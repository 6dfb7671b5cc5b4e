# Model card of barn.safetensors, written by `ros_jackal_ext model card` from "runs/td3_barn_800k/seed_4/logs".
# The card test (test/evaluation/test_model_cards.py) re-evaluates `evaluation` on its test set.
name: "barn"
weights: "barn.safetensors"  # file beside this card
dtype: "fp32"  # storage dtype of the weights (loaded as fp32)
sha256: "eddf17aa8462f98e769844a73b8c092075049d48da8107ff563a775e6feeb441"  # of the weights file
training:
  config: "configs/td3_barn_800k.yaml"  # run config
  commit: "197e1965fdab80ec5287264629d966e5c88b4374"  # git commit of the code that trained it
  seed: 4  # td3.seed
  env_steps: 800005  # env steps at the stop
  wall_time_s: 2065.5  # s of training
  success: 0.9233  # training success rate at the stop (stats window)
  collision: 0.0767  # training collision rate at the stop
  thresholds:  # first crossing of each success level (300-episode window)
    "0.5":
      env_steps: 43036
      wall_s: 105.5
    "0.8":
      env_steps: 117283
      wall_s: 299.3
    "0.9":
      env_steps: 434219
      wall_s: 1096.9
    "0.95":
      env_steps: 688568
      wall_s: 1770.8
evaluation:
  paths: "configs/paths/barn_test.yaml"  # test set (path file)
  n_tasks: 10  # tasks, one run each
  successes: 9  # tasks with success
  success: 0.9  # successes / n_tasks
  success_ci95: [0.5958, 0.9821]  # Wilson 95 % interval
  mean_score: 88.9  # thesis score (eqs. 4.3-4.7), mean over tasks
  collisions: 0.2  # contact events per task
  preset: "thesis"  # score preset
  planner: "none"  # evaluate --planner
  cpu: "x86_64 AMD EPYC"  # CPU of the evaluation (exact checks need the same)
description: "td3_barn_800k.yaml seed 4: the BARN Challenge protocol's task in 200 challenge-like worlds, 800k steps; the best of four seeds on the challenge's worlds 0-49 (seed 2, barn until 2026-12-21, ties it on success and ships as barn_800k_s2); --model barn+dwa adds the DWA safety shield"
cast_max_action_error: 0.0  # normalised action units, vs fp32
