env_id: littledog/Crawl-v0
algo: ppo
seed: 4
timesteps: 400000
n_envs: 4
max_episode_steps: 2000
env_kwargs:
  controller: hybrid
  forward_speed_cap: 0.1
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
  learning_rate: 0.0001
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs: '{''net_arch'': {''pi'': [128, 128], ''vf'': [128, 128]}, ''log_std_init'':
    -1.0}'
init_from: policies/crawl-hybrid
log_std: -1.5
command: python training/train.py --env littledog/Crawl-v0 --controller hybrid --timesteps
  400000 --seed 4 --name ft13a --runs-dir /tmp/runs13 --env-kwarg forward_speed_cap=0.1
  --set learning_rate=0.0001 --init-from policies/crawl-hybrid --log-std -1.5 --eval-freq
  1000000000 --checkpoint-freq 100000 --no-progress
