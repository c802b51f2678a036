# The wide crawl: the lowered crawl (`docs/lowered-crawl/config.yml`) with its reference
# footholds 1 cm wider on each side (swing_widening 0.01 m). Two thirds of the lowered crawl's
# falls began in a hind swing and most of those rolled over the stance side of the narrow
# triangle a hind swing stands on. 1 cm was chosen over 2 cm on seeds 21000-21399 at
# difficulty 0.4 (23 and 34 falls in 400; the lowered crawl 31) and held on seeds
# 22000-22399 (15 falls; the lowered crawl 36); `training/evaluate.py docs/wide-crawl
# --zero-actions` measures it on others, `docs/timed-swing-training.md` has the figures.
# Everything else is the lowered crawl's.
env_id: littledog/Crawl-v0
algo: ppo
env_kwargs:
  controller: hybrid
  terrain: rough
  terrain_difficulty: 0.4
  swing_lift_height: 0.05
  swing_lift_margin: 0.003922881176241727
  swing_lift_wait: null
  com_guard_margin: 0.0050039832066793325
  com_guard_next_triangle: true
  com_velocity_scale:
  - 0.15
  - 0.2
  - 0.05
  swing_touchdown_speed: 0.2
  capture_point: true
  swing_reach:
  - 0.0878690608296412
  - 0.04
  swing_stride: 0.14626695703499693
  swing_widening: 0.01
  foothold_search: 0.03
  com_centering: true
  swing_duration: 0.3955355805381345
  com_height: 0.106
  stance_placing: true
  com_speed: 0.06980614817748501
  swing_touchdown_force: 6.005274016745863
  load_compensation: true
  com_speed_waits: true
  shift_duration: 0.044710061182928654
  com_speed_lead: 0.023656769614489502
