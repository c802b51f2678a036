env_id: littledog/CrawlRough-v1
algo: ppo
seed: 83
timesteps: 1200000
n_envs: 8
max_episode_steps: 2000
env_kwargs:
  controller: hybrid
  action_scale:
    com_velocity:
    - 0.03
    - 0.0
    - 0.0
    swing_velocity:
    - 0.0
    - 0.0
    - 0.0
normalize:
  norm_obs: true
  norm_reward: true
policy: MlpPolicy
algo_kwargs:
  n_steps: 512
  batch_size: 256
  gamma: 0.998
  gae_lambda: 0.95
  n_epochs: 10
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs: '{''net_arch'': {''pi'': [128, 128], ''vf'': [128, 128]}, ''log_std_init'':
    -1.0}'
init_from: null
log_std: -2.5
terrain_curriculum: null
curriculum_promote_x: null
command: python training/train.py --env littledog/Crawl-v0 --controller hybrid --timesteps
  1200000 --runs-dir runs --n-envs 8 --env-kwarg terrain=rough --env-kwarg terrain_difficulty=0.4
  --env-kwarg swing_lift_height=0.05 --env-kwarg swing_lift_margin=0.003922881176241727
  --env-kwarg swing_lift_wait=null --env-kwarg com_guard_margin=0.0050039832066793325
  --env-kwarg com_guard_next_triangle=true --env-kwarg com_velocity_scale=[0.03,0.0,0.0]
  --env-kwarg swing_touchdown_speed=0.2 --env-kwarg capture_point=true --env-kwarg
  swing_reach=[0.0878690608296412,0.04] --env-kwarg swing_stride=0.138 --env-kwarg
  swing_widening=0.01 --env-kwarg swing_lengthening=0.01 --env-kwarg foothold_search=0.03
  --env-kwarg com_centering=true --env-kwarg swing_duration=0.3955355805381345 --env-kwarg
  com_height=0.106 --env-kwarg stance_placing=true --env-kwarg com_speed=0.06980614817748501
  --env-kwarg swing_touchdown_force=6.005274016745863 --env-kwarg load_compensation=true
  --env-kwarg com_speed_waits=true --env-kwarg shift_duration=0.044710061182928654
  --env-kwarg com_speed_lead=0.023656769614489502 --env-kwarg swing_velocity_scale=[0.0,0.0,0.0]
  --env-kwarg perception=true --env-kwarg forward_speed_cap=0.1 --env-kwarg stability_reward_weight=10.0
  --env-kwarg healthy_reward=2.0 --set gamma=0.998 --log-std -2.5 --eval-freq 1000000000
  --checkpoint-freq 400000 --speed-eval-freq 0 --no-progress --seed 83 --name crawl-long-r83
command_note: the run was made on littledog/Crawl-v0 with the long crawl's unrounded
  values (gaits.LONG rounds them; REPRODUCE.md)
