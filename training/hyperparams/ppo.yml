# PPO hyperparameters in rl-baselines3-zoo's format: one entry per environment id.
# Project choices (no published LittleDog set exists): a small MLP, 2048-step rollouts across
# the batch, and VecNormalize on observations and rewards.
littledog/Crawl-v1: &crawl
  n_envs: 4
  n_timesteps: !!float 2e6
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  n_steps: 512
  batch_size: 256
  gamma: 0.995
  gae_lambda: 0.95
  n_epochs: 10
  learning_rate: !!float 3e-4
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs: "dict(net_arch=dict(pi=[128, 128], vf=[128, 128]), log_std_init=-1.0)"

littledog/JointCrawl-v1: &jointcrawl
  n_envs: 4
  n_timesteps: !!float 2e6
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  n_steps: 512
  batch_size: 256
  gamma: 0.995
  gae_lambda: 0.95
  n_epochs: 10
  learning_rate: !!float 3e-4
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs: "dict(net_arch=dict(pi=[128, 128], vf=[128, 128]), log_std_init=-1.0)"

# The rough-terrain variants: policies/crawl-rough's and policies/jointcrawl-rough's recipe
# (8 environments, 1.2 M steps, a longer horizon, gamma 0.998: a fall seconds ahead on the
# rocks still counts).
littledog/CrawlRough-v1:
  <<: *crawl
  n_envs: 8
  n_timesteps: !!float 1.2e6
  gamma: 0.998

littledog/JointCrawlRough-v1:
  <<: *jointcrawl
  n_envs: 8
  n_timesteps: !!float 1.2e6
  gamma: 0.998

# The learned flat crawl (issue 40; docs/training.md, "The crawl recipe"): a residual on the
# brisk crawl from scratch. 8 environments × 256 steps, 5 epochs of 512-sample minibatches
# (32 × 64 trains faster but learned a worse crawl; the learner's share of the wall time:
# training/research/learner_throughput.py, docs/training.md), gamma 0.99, and a small initial action noise (σ = 0.22 of the action box): σ = 1 drowns the
# reference gait.
littledog/CrawlBrisk-v1: &brisk
  n_envs: 8
  n_timesteps: !!float 1e6
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  n_steps: 256
  batch_size: 512
  gamma: 0.99
  gae_lambda: 0.95
  n_epochs: 5
  learning_rate: !!float 3e-4
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs: "dict(net_arch=dict(pi=[128, 128], vf=[128, 128]), log_std_init=-1.5)"

littledog/JointCrawlBrisk-v1: *brisk

# Version 0 (the flat keywords) trains as version 1.
littledog/Crawl-v0: *crawl
littledog/JointCrawl-v0: *jointcrawl
