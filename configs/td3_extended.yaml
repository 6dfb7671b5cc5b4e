# The thesis's extended training run (Extended-ROS-Jackal-Environment model/config.yaml, see
# extended_notes.md section 7): randomized start/goal tasks in the 16 custom worlds, TD3, 6 actors.
# Run it with:  ros_jackal_ext train --config configs/td3_extended.yaml --actors 6
env:
  env_id: ros_jackal_ext/MotionControlContinuousLaser-v0
  seed: 14                      # world order and episode resets (with actor id and episode)
  worlds: [world_0.world, world_1.world, world_2.world, world_3.world, world_4.world,
           world_5.world, world_6.world, world_7.world, world_8.world, world_9.world,
           world_10.world, world_11.world, world_12.world, world_13.world, world_14.world,
           world_15.world]
  kwargs:
    task: randomized            # a fresh start/goal pair every episode (thesis 3.1.1)
    task_min_distance: 8.0      # m, start-goal distance
    task_max_distance: 11.0     # m
    task_clearance: 1.7         # m, from start and goal to every obstacle surface
    max_step: 420               # steps (0.2 s each) before truncation
    time_step: 0.2              # s per action (5 Hz)
    slack_reward: 0.0
    failure_reward: 0.0
    success_reward: 20.0
    collision_reward: -1.0
    goal_reward: 1.0            # per metre of progress
    max_collision: 1            # the first contact ends the episode
    laser_clip: 5.0             # m
    min_v: -1.0                 # m/s
    max_v: 2.0                  # m/s
    min_w: -3.14                # rad/s
    max_w: 3.14                 # rad/s
td3:
  actor_lr: 1.0e-5
  critic_lr: 2.0e-5
  batch_size: 128
  gamma: 0.99
  tau: 0.005
  policy_noise: 0.2             # target policy smoothing std (normalised action units)
  noise_clip: 0.5
  policy_freq: 2                # upstream update_actor_freq
  n_step: 4
  exploration_noise_start: 0.1
  exploration_noise_end: 0.0999
  hidden: 512                   # encoder 2x512, head 2x512 (ros_jackal's MLP)
  encoder_layers: 2
  head_layers: 2
  stack_frame: 1
  obs_dim: 724                  # 720 beams + goal (2) + last action (2)
  action_dim: 2
  buffer_size: 800000           # transitions (observation rows)
  bf16: auto                    # bf16 autocast only where native and measured faster (2x with AMX)
  seed: 14
training:
  max_steps: 4000000            # env steps
  pre_collect: 4096             # env steps before the first update
  collect_per_step: 4096        # env steps per iteration ...
  update_per_step: 1024         # ... then this many TD3 updates (update-to-data 0.25)
  log_interval: 2               # iterations between TensorBoard writes (upstream log_intervals)
  checkpoint_interval: 25       # iterations between checkpoints (about 100k env steps)
  keep_checkpoints: 2
  keep_policies: 3
  stats_window: 300             # episodes in train/* statistics
  world_stats_window: 20        # episodes per world in <world>/* statistics
  torch_threads: 2              # learner threads (bench_actors: 69 updates/s vs 41 with 1)
actors:
  num_actors: 6
  max_pending: 2                # unread episodes per actor before it waits: with 20, actors ran
                                # ~50k steps (12 policy versions) ahead of the learner; the
                                # thesis collected synchronously with the current policy
  torch_threads: 1
  lockstep: false               # true: exact rounds, one config gives one run bit for bit
                                # (docs/buffer_protocol.md rule 10; 0.75x the steps/s)
