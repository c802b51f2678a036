env_id: littledog/Crawl-v1
algo: ppo
seed: 8
timesteps: 800000
n_envs: 4
max_episode_steps: 2000
env_kwargs:
  controller: hybrid
  reward:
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
init_from: /tmp/runs13/ft13d
log_std: -2.0
command: python training/train.py --env littledog/Crawl-v0 --controller hybrid --timesteps
  800000 --seed 8 --name ft13e --runs-dir /tmp/runs13 --env-kwarg forward_speed_cap=0.1
  --set learning_rate=0.0001 --init-from /tmp/runs13/ft13d --log-std -2.0 --eval-freq
  1000000000 --checkpoint-freq 100000 --no-progress
command_note: the run was made on littledog/Crawl-v0 with the same configuration (v1
  steps exactly as v0 did)
