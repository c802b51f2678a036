env_id: littledog/Crawl-v0
algo: ppo
seed: 7
timesteps: 300000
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
  learning_rate: 5.0e-05
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs: '{''net_arch'': {''pi'': [128, 128], ''vf'': [128, 128]}, ''log_std_init'':
    -1.0}'
init_from: /tmp/runs13/ft13c
log_std: -3.0
command: python training/train.py --env littledog/Crawl-v0 --controller hybrid --timesteps
  300000 --seed 7 --name ft13d --runs-dir /tmp/runs13 --env-kwarg forward_speed_cap=0.1
  --set learning_rate=0.00005 --init-from /tmp/runs13/ft13c --log-std -3.0 --eval-freq
  1000000000 --checkpoint-freq 50000 --no-progress
