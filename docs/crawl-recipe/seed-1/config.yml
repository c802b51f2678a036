env_id: littledog/CrawlBrisk-v1
algo: ppo
seed: 1
timesteps: 1000000
n_envs: 8
max_episode_steps: 2000
env_kwargs:
  controller: hybrid
  domain_randomization:
    friction: null
    body_mass_scale: null
    body_com_offset: 0
    servo_gain_scale:
    - 0.75
    - 1.25
    action_latency: false
    observation_noise: 0
    push_impulse: 0
normalize:
  norm_obs: true
  norm_reward: true
policy: MlpPolicy
algo_kwargs:
  n_steps: 256
  batch_size: 512
  gamma: 0.99
  gae_lambda: 0.95
  n_epochs: 5
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs: '{''net_arch'': {''pi'': [128, 128], ''vf'': [128, 128]}, ''log_std_init'':
    -1.5}'
init_from: null
log_std: null
terrain_curriculum: null
curriculum_promote_x: null
command: 'python training/train.py --env littledog/CrawlBrisk-v1 --seed 1 --eval-freq
  0 --name brisk-1 --runs-dir /tmp/rdr --no-progress --env-kwarg domain_randomization={friction:
  null, body_mass_scale: null, body_com_offset: 0, servo_gain_scale: [0.75, 1.25],
  action_latency: false, observation_noise: 0, push_impulse: 0}'
