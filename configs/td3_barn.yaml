# A model for the BARN Challenge protocol (ros_jackal_ext barn; docs/evaluation.md#barn): the
# challenge's task (start (-2.25, 3) facing +y, goal 10 m ahead, success within 1 m, 100 s) in
# 200 BARN-style worlds of our own generator whose field-cylinder counts follow the challenge's
# worlds 0-99 (sim/worldgen/barn.py challenge_like_world; the challenge's worlds are never
# training data). Learner, exploration and schedule: td3_extended_fast.yaml's.
# Run it with:  ros_jackal_ext train --config configs/td3_barn.yaml --seed 1
env:
  env_id: ros_jackal_ext/MotionControlContinuousLaser-v0
  seed: 14                      # world order and episode resets (with actor id and episode)
  worlds: [barn_challenge_like/world_0.world, barn_challenge_like/world_1.world,
           barn_challenge_like/world_2.world, barn_challenge_like/world_3.world,
           barn_challenge_like/world_4.world, barn_challenge_like/world_5.world,
           barn_challenge_like/world_6.world, barn_challenge_like/world_7.world,
           barn_challenge_like/world_8.world, barn_challenge_like/world_9.world,
           barn_challenge_like/world_10.world, barn_challenge_like/world_11.world,
           barn_challenge_like/world_12.world, barn_challenge_like/world_13.world,
           barn_challenge_like/world_14.world, barn_challenge_like/world_15.world,
           barn_challenge_like/world_16.world, barn_challenge_like/world_17.world,
           barn_challenge_like/world_18.world, barn_challenge_like/world_19.world,
           barn_challenge_like/world_20.world, barn_challenge_like/world_21.world,
           barn_challenge_like/world_22.world, barn_challenge_like/world_23.world,
           barn_challenge_like/world_24.world, barn_challenge_like/world_25.world,
           barn_challenge_like/world_26.world, barn_challenge_like/world_27.world,
           barn_challenge_like/world_28.world, barn_challenge_like/world_29.world,
           barn_challenge_like/world_30.world, barn_challenge_like/world_31.world,
           barn_challenge_like/world_32.world, barn_challenge_like/world_33.world,
           barn_challenge_like/world_34.world, barn_challenge_like/world_35.world,
           barn_challenge_like/world_36.world, barn_challenge_like/world_37.world,
           barn_challenge_like/world_38.world, barn_challenge_like/world_39.world,
           barn_challenge_like/world_40.world, barn_challenge_like/world_41.world,
           barn_challenge_like/world_42.world, barn_challenge_like/world_43.world,
           barn_challenge_like/world_44.world, barn_challenge_like/world_45.world,
           barn_challenge_like/world_46.world, barn_challenge_like/world_47.world,
           barn_challenge_like/world_48.world, barn_challenge_like/world_49.world,
           barn_challenge_like/world_50.world, barn_challenge_like/world_51.world,
           barn_challenge_like/world_52.world, barn_challenge_like/world_53.world,
           barn_challenge_like/world_54.world, barn_challenge_like/world_55.world,
           barn_challenge_like/world_56.world, barn_challenge_like/world_57.world,
           barn_challenge_like/world_58.world, barn_challenge_like/world_59.world,
           barn_challenge_like/world_60.world, barn_challenge_like/world_61.world,
           barn_challenge_like/world_62.world, barn_challenge_like/world_63.world,
           barn_challenge_like/world_64.world, barn_challenge_like/world_65.world,
           barn_challenge_like/world_66.world, barn_challenge_like/world_67.world,
           barn_challenge_like/world_68.world, barn_challenge_like/world_69.world,
           barn_challenge_like/world_70.world, barn_challenge_like/world_71.world,
           barn_challenge_like/world_72.world, barn_challenge_like/world_73.world,
           barn_challenge_like/world_74.world, barn_challenge_like/world_75.world,
           barn_challenge_like/world_76.world, barn_challenge_like/world_77.world,
           barn_challenge_like/world_78.world, barn_challenge_like/world_79.world,
           barn_challenge_like/world_80.world, barn_challenge_like/world_81.world,
           barn_challenge_like/world_82.world, barn_challenge_like/world_83.world,
           barn_challenge_like/world_84.world, barn_challenge_like/world_85.world,
           barn_challenge_like/world_86.world, barn_challenge_like/world_87.world,
           barn_challenge_like/world_88.world, barn_challenge_like/world_89.world,
           barn_challenge_like/world_90.world, barn_challenge_like/world_91.world,
           barn_challenge_like/world_92.world, barn_challenge_like/world_93.world,
           barn_challenge_like/world_94.world, barn_challenge_like/world_95.world,
           barn_challenge_like/world_96.world, barn_challenge_like/world_97.world,
           barn_challenge_like/world_98.world, barn_challenge_like/world_99.world,
           barn_challenge_like/world_100.world, barn_challenge_like/world_101.world,
           barn_challenge_like/world_102.world, barn_challenge_like/world_103.world,
           barn_challenge_like/world_104.world, barn_challenge_like/world_105.world,
           barn_challenge_like/world_106.world, barn_challenge_like/world_107.world,
           barn_challenge_like/world_108.world, barn_challenge_like/world_109.world,
           barn_challenge_like/world_110.world, barn_challenge_like/world_111.world,
           barn_challenge_like/world_112.world, barn_challenge_like/world_113.world,
           barn_challenge_like/world_114.world, barn_challenge_like/world_115.world,
           barn_challenge_like/world_116.world, barn_challenge_like/world_117.world,
           barn_challenge_like/world_118.world, barn_challenge_like/world_119.world,
           barn_challenge_like/world_120.world, barn_challenge_like/world_121.world,
           barn_challenge_like/world_122.world, barn_challenge_like/world_123.world,
           barn_challenge_like/world_124.world, barn_challenge_like/world_125.world,
           barn_challenge_like/world_126.world, barn_challenge_like/world_127.world,
           barn_challenge_like/world_128.world, barn_challenge_like/world_129.world,
           barn_challenge_like/world_130.world, barn_challenge_like/world_131.world,
           barn_challenge_like/world_132.world, barn_challenge_like/world_133.world,
           barn_challenge_like/world_134.world, barn_challenge_like/world_135.world,
           barn_challenge_like/world_136.world, barn_challenge_like/world_137.world,
           barn_challenge_like/world_138.world, barn_challenge_like/world_139.world,
           barn_challenge_like/world_140.world, barn_challenge_like/world_141.world,
           barn_challenge_like/world_142.world, barn_challenge_like/world_143.world,
           barn_challenge_like/world_144.world, barn_challenge_like/world_145.world,
           barn_challenge_like/world_146.world, barn_challenge_like/world_147.world,
           barn_challenge_like/world_148.world, barn_challenge_like/world_149.world,
           barn_challenge_like/world_150.world, barn_challenge_like/world_151.world,
           barn_challenge_like/world_152.world, barn_challenge_like/world_153.world,
           barn_challenge_like/world_154.world, barn_challenge_like/world_155.world,
           barn_challenge_like/world_156.world, barn_challenge_like/world_157.world,
           barn_challenge_like/world_158.world, barn_challenge_like/world_159.world,
           barn_challenge_like/world_160.world, barn_challenge_like/world_161.world,
           barn_challenge_like/world_162.world, barn_challenge_like/world_163.world,
           barn_challenge_like/world_164.world, barn_challenge_like/world_165.world,
           barn_challenge_like/world_166.world, barn_challenge_like/world_167.world,
           barn_challenge_like/world_168.world, barn_challenge_like/world_169.world,
           barn_challenge_like/world_170.world, barn_challenge_like/world_171.world,
           barn_challenge_like/world_172.world, barn_challenge_like/world_173.world,
           barn_challenge_like/world_174.world, barn_challenge_like/world_175.world,
           barn_challenge_like/world_176.world, barn_challenge_like/world_177.world,
           barn_challenge_like/world_178.world, barn_challenge_like/world_179.world,
           barn_challenge_like/world_180.world, barn_challenge_like/world_181.world,
           barn_challenge_like/world_182.world, barn_challenge_like/world_183.world,
           barn_challenge_like/world_184.world, barn_challenge_like/world_185.world,
           barn_challenge_like/world_186.world, barn_challenge_like/world_187.world,
           barn_challenge_like/world_188.world, barn_challenge_like/world_189.world,
           barn_challenge_like/world_190.world, barn_challenge_like/world_191.world,
           barn_challenge_like/world_192.world, barn_challenge_like/world_193.world,
           barn_challenge_like/world_194.world, barn_challenge_like/world_195.world,
           barn_challenge_like/world_196.world, barn_challenge_like/world_197.world,
           barn_challenge_like/world_198.world, barn_challenge_like/world_199.world]
  kwargs:
    task: fixed                 # the protocol's one start and goal in every world
    init_position: [-2.25, 3.0, 1.57]  # the challenge's start (run.py), world frame
    goal_position: [0.0, 10.0, 0.0]    # 10 m ahead: the world point (-2.25, 13)
    success_radius: 1.0         # m, the protocol's (the thesis's 0.5 m would under-count)
    max_step: 500               # 100 s at 0.2 s per step: the protocol's timeout
    time_step: 0.2              # s per action (5 Hz)
    slack_reward: 0.0           # reward eq. 4.1 unchanged: the policies already drive at the
    failure_reward: 0.0         # 2 m/s cap (extended_fast scores 0.499 of 0.5 per success on
    success_reward: 20.0        # BARN), so speed needs no shaping; success is what is missing
    collision_reward: -1.0
    goal_reward: 1.0            # per metre of progress
    max_collision: 1            # the first contact ends the episode (as the protocol)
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
