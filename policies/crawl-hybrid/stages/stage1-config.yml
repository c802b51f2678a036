env_id: littledog/Crawl-v0
algo: ppo
seed: 0
timesteps: 1200000
n_envs: 4
max_episode_steps: 2000
env_kwargs:
  controller: hybrid
  solver_iterations: 2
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
command: python training/train.py --env littledog/Crawl-v0 --controller hybrid --timesteps
  1200000 --seed 0 --name crawl-hybrid --runs-dir /tmp/runs --env-kwarg solver_iterations=2
  --eval-freq 100000 --eval-episodes 3 --no-progress
