# The non-extended task (td3_non_extended.yaml's env: the fixed BARN task in the 50 training
# worlds) trained with the fast learner of td3_extended_fast.yaml. With extended_fast it makes a
# pair that differs only in the task, so experiment 1 (extended vs non-extended, thesis 4.2) can
# be run over several seeds in minutes; the thesis-configuration pair stays the reference.
# Run it with:  ros_jackal_ext train --config configs/td3_non_extended_fast.yaml --seed N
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
  actor_lr: 3.0e-4              # thesis 1e-5: 30x, the usual TD3 rate (Fujimoto et al.); the
                                # LayerNorms below keep it stable
  critic_lr: 3.0e-4             # thesis 2e-5: 15x (1e-3 learnt as fast early, then stalled)
  batch_size: 128
  gamma: 0.99
  tau: 0.005
  policy_noise: 0.2             # target policy smoothing std (normalised action units)
  noise_clip: 0.5
  policy_freq: 2                # upstream update_actor_freq
  n_step: 4
  exploration_noise_start: 0.3  # thesis 0.1 -> 0.0999: wider exploration early finds detours
  exploration_noise_end: 0.05   # (50 % success at 38-62k steps instead of 54-74k); linear over
                                # max_steps, so 0.12 at 290k steps, where runs pass 90 %: the
                                # success window is not flattered by less noise than the thesis's
  hidden: 128                   # thesis 512: 128-wide networks learnt faster per step here
                                # (256 and 512 with these rates started slower) and update 4x
                                # faster
  encoder_layers: 2
  head_layers: 2
  laser_pool: 4                 # thesis 1 (raw 720 beams): the nearest return of each 1.5 deg
                                # sector, 184 inputs instead of 724 (no obstacle is averaged
                                # away; 3 deg sectors narrowed gaps and passed 80 % later)
  layer_norm: true              # thesis none: LayerNorm before every hidden ReLU (as DroQ and
                                # CrossQ); without it, runs at these rates stalled near 65 %
  stack_frame: 1
  obs_dim: 724                  # 720 beams + goal (2) + last action (2): the env is unchanged
  action_dim: 2
  buffer_size: 800000           # transitions (observation rows)
  bf16: auto                    # at 128 wide bf16 measured slower even with AMX: auto keeps fp32
  seed: 14
training:
  max_steps: 400000             # env steps (also the exploration schedule's length)
  pre_collect: 4096             # env steps before the first update
  collect_per_step: 1024        # thesis 4096: four times as many policy versions per env step
  update_per_step: 256          # ... keeping the thesis's update-to-data ratio of 0.25
  log_interval: 4               # iterations between TensorBoard writes (every 4,096 steps)
  checkpoint_interval: 100      # iterations between checkpoints (about 100k env steps)
  keep_checkpoints: 2
  keep_policies: 3
  stats_window: 300             # episodes in train/* statistics (as the thesis config)
  world_stats_window: 20        # episodes per world in <world>/* statistics
  torch_threads: 1              # thesis 2: small matrices gain nothing from a second thread,
                                # which the actors then have
actors:
  num_actors: 6
  max_pending: 2                # unread episodes per actor before it waits (as the thesis config)
  torch_threads: 1
  lockstep: false               # true: exact rounds, one config gives one run bit for bit
