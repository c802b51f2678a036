# PPO hyperparameters for Ray RLlib's new API stack (training/rllib_train.py): one entry per
# environment id. Project choices, the same as ppo.yml's for stable-baselines3 where the two
# libraries share a concept (discount, GAE, epochs, minibatch, learning rate, clip, network),
# so that the two trainers are comparable: a rollout of 512 steps per environment, 4
# environments per env runner (one Rust batch each). RLlib normalises no observations by
# default; `obs_filter: MeanStdFilter` adds its running mean/std filter (VecNormalize's
# counterpart), whose state is saved in the checkpoint.
littledog/Crawl-v1: &crawl
  envs_per_env_runner: 4
  rollout_fragment_length: 512
  gamma: 0.995
  lambda_: 0.95
  lr: !!float 3e-4
  num_epochs: 10
  minibatch_size: 256
  clip_param: 0.2
  entropy_coeff: 0.0
  vf_clip_param: 100.0
  fcnet_hiddens: [128, 128]
  fcnet_activation: tanh
  obs_filter: MeanStdFilter

littledog/JointCrawl-v1: &jointcrawl
  envs_per_env_runner: 4
  rollout_fragment_length: 512
  gamma: 0.995
  lambda_: 0.95
  lr: !!float 3e-4
  num_epochs: 10
  minibatch_size: 256
  clip_param: 0.2
  entropy_coeff: 0.0
  vf_clip_param: 100.0
  fcnet_hiddens: [128, 128]
  fcnet_activation: tanh
  obs_filter: MeanStdFilter

littledog/CrawlRough-v1: *crawl
littledog/JointCrawlRough-v1: *jointcrawl
littledog/CrawlBrisk-v1: *crawl
littledog/JointCrawlBrisk-v1: *jointcrawl

# Version 0 (the flat keywords) trains as version 1.
littledog/Crawl-v0: *crawl
littledog/JointCrawl-v0: *jointcrawl
