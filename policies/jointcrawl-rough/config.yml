env_id: littledog/JointCrawlRough-v1
algo: ppo
seed: 83
timesteps: 1200000
n_envs: 8
max_episode_steps: 2000
env_kwargs: {}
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
log_std: null
terrain_curriculum: null
curriculum_promote_x: null
command: python training/train.py --env littledog/JointCrawl-v0 --timesteps 1200000
  --runs-dir runs --n-envs 8 --env-kwarg terrain=rough --env-kwarg terrain_difficulty=0.4
  --env-kwarg perception=true --env-kwarg forward_speed_cap=0.1 --env-kwarg stability_reward_weight=10.0
  --env-kwarg healthy_reward=2.0 --set gamma=0.998 --eval-freq 1000000000 --checkpoint-freq
  400000 --speed-eval-freq 0 --no-progress --seed 83 --name jointcrawl-rough-j83
command_note: the run was made on littledog/JointCrawl-v0 with the same configuration
  (v1 steps exactly as v0 did)
