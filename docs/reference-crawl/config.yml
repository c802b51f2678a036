# The reference crawl: the environment's own gait with zero actions (`training/evaluate.py
# docs/reference-crawl --zero-actions`), the base a residual policy trains on. The static
# crawl's gate and guard (1 cm, the coming triangle, on the extrapolated COM), the reach box,
# the reference swing (10 cm stride) and its terrain-aware footholds and clearance
# (`foothold_search`, 3 cm). Remove `foothold_search` for the reference without them.
env_id: littledog/Crawl-v0
algo: ppo
env_kwargs:
  controller: hybrid
  terrain: rough
  terrain_difficulty: 0.4
  swing_lift_height: 0.05
  swing_lift_margin: 0.01
  swing_lift_wait: null
  com_guard_margin: 0.01
  com_guard_next_triangle: true
  com_velocity_scale: [0.15, 0.2, 0.05]
  swing_touchdown_speed: 0.2
  capture_point: true
  swing_reach: [0.06, 0.04]
  swing_stride: 0.1
  foothold_search: 0.03
