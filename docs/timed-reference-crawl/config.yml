# The timed reference crawl: the reference crawl (`docs/reference-crawl/config.yml`: the
# static crawl's gate and guard on the extrapolated COM, the reach box, the terrain-aware
# footholds, the 5 cm lift-off) with the timed reference swing (0.4 s, 10 cm strides), the
# reference COM shift and the reference COM height (0.11 m above the stance feet, 2 cm below
# the home pose's: holding the home pose's height on the rocks makes it fall more).
# `training/evaluate.py docs/timed-reference-crawl --zero-actions` measures it;
# `docs/timed-swing-training.md` has its figures.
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
  com_centering: true
  swing_duration: 0.4
  com_height: 0.11
