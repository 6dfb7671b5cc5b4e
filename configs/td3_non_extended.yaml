# The non-extended run (ros_jackal's e2e_default_TD3.yaml): the fixed BARN task (start (-2, 3)
# facing +y, goal 10 m ahead) in the 50 training worlds of worlds/barn/split.yaml, TD3, 6 actors.
# Run it with:  ros_jackal_ext train --config configs/td3_non_extended.yaml --actors 6
env:
  env_id: ros_jackal_ext/MotionControlContinuousLaser-v0
  seed: 14                      # world order and episode resets (with actor id and episode)
  worlds: [barn/world_0.world, barn/world_1.world, barn/world_2.world, barn/world_3.world,
           barn/world_6.world, barn/world_7.world, barn/world_8.world, barn/world_9.world,
           barn/world_10.world, barn/world_11.world, barn/world_12.world, barn/world_13.world,
           barn/world_14.world, barn/world_15.world, barn/world_16.world, barn/world_17.world,
           barn/world_18.world, barn/world_19.world, barn/world_21.world, barn/world_22.world,
           barn/world_23.world, barn/world_24.world, barn/world_25.world, barn/world_26.world,
           barn/world_27.world, barn/world_28.world, barn/world_29.world, barn/world_30.world,
           barn/world_31.world, barn/world_32.world, barn/world_33.world, barn/world_36.world,
           barn/world_37.world, barn/world_38.world, barn/world_39.world, barn/world_41.world,
           barn/world_42.world, barn/world_44.world, barn/world_45.world, barn/world_46.world,
           barn/world_47.world, barn/world_48.world, barn/world_49.world, barn/world_53.world,
           barn/world_54.world, barn/world_55.world, barn/world_56.world, barn/world_57.world,
           barn/world_58.world, barn/world_59.world]
  kwargs:
    task: fixed                 # the same start and goal every episode
    init_position: [-2.0, 3.0, 1.57]   # x (m), y (m), yaw (rad), world frame
    goal_position: [0.0, 10.0, 0.0]    # x, y relative to init_position (m); yaw
    max_step: 400               # steps (0.2 s each) before truncation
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
  buffer_size: 200000           # transitions (observation rows)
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
