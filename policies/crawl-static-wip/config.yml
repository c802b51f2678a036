env_id: littledog/Crawl-v0
algo: ppo
seed: 25
timesteps: 8000000
n_envs: 8
max_episode_steps: 2000
env_kwargs:
  controller: hybrid
  terrain: rough
  perception: true
  forward_speed_cap: 0.1
  swing_lift_height: 0.05
  swing_lift_margin: 0.01
  swing_lift_wait: null
  com_guard_margin: 0.01
  com_guard_next_triangle: true
  com_velocity_scale:
  - 0.15
  - 0.2
  - 0.05
  swing_touchdown_speed: 0.2
  stability_reward_weight: 10.0
normalize:
  norm_obs: true
  norm_reward: true
policy: MlpPolicy
algo_kwargs:
  n_steps: 512
  batch_size: 256
  gamma: 0.995
  gae_lambda: 0.95
  n_epochs: 10
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs: '{''net_arch'': {''pi'': [128, 128], ''vf'': [128, 128]}, ''log_std_init'':
    -1.0}'
init_from: runs/r24/checkpoints/rl_model_1000000_steps.zip
log_std: null
terrain_curriculum:
- 0.0
- 0.05
- 0.6
curriculum_promote_x: 0.9
command: python training/train.py --env littledog/Crawl-v0 --controller hybrid --timesteps
  8000000 --runs-dir runs --n-envs 8 --env-kwarg terrain=rough --env-kwarg perception=true
  --env-kwarg forward_speed_cap=0.1 --env-kwarg swing_lift_height=0.05 --env-kwarg
  swing_lift_margin=0.01 --env-kwarg swing_lift_wait=null --env-kwarg com_guard_margin=0.01
  --env-kwarg com_guard_next_triangle=true --env-kwarg com_velocity_scale=[0.15,0.2,0.05]
  --env-kwarg swing_touchdown_speed=0.2 --env-kwarg stability_reward_weight=10.0 --terrain-curriculum
  0.0:0.05:0.6 --curriculum-promote-x 0.9 --eval-freq 1000000000 --checkpoint-freq
  200000 --speed-eval-freq 400000 --speed-eval-episodes 5 --no-progress --seed 25
  --name r25 --init-from runs/r24/checkpoints/rl_model_1000000_steps.zip
