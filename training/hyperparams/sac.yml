# SAC hyperparameters in rl-baselines3-zoo's format (project choices).
littledog/Crawl-v1: &crawl
  n_envs: 2
  n_timesteps: !!float 1e6
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.995
  policy_kwargs: "dict(net_arch=[256, 256])"

littledog/JointCrawl-v1: &jointcrawl
  n_envs: 2
  n_timesteps: !!float 1e6
  policy: 'MlpPolicy'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.995
  policy_kwargs: "dict(net_arch=[256, 256])"

littledog/CrawlRough-v1: *crawl
littledog/JointCrawlRough-v1: *jointcrawl
littledog/CrawlBrisk-v1: *crawl
littledog/JointCrawlBrisk-v1: *jointcrawl

# Version 0 (the flat keywords) trains as version 1.
littledog/Crawl-v0: *crawl
littledog/JointCrawl-v0: *jointcrawl
