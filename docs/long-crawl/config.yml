# The long crawl: the wide crawl (`docs/wide-crawl/config.yml`) with its reference footholds
# 1 cm further forward for the front feet and 1 cm further back for the hind ones
# (swing_lengthening 0.01 m), and a 13.8 cm stride instead of 14.6 cm. Most of the wide
# crawl's falls pitched, nose down over the front feet; the longer stance was chosen on seeds
# 25000-25399 at difficulty 0.4 (8 falls in 400 at 7.42 cm/s; the wide crawl 16, the longer
# stance with the wide crawl's stride 13, with 2 cm 23) and held on seeds 26000-26399 (8
# falls; the wide crawl 24); `training/evaluate.py docs/long-crawl --zero-actions` measures
# it on others, `docs/timed-swing-training.md` has the figures. Everything else is the wide
# crawl's.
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
  swing_stride: 0.138
  swing_widening: 0.01
  swing_lengthening: 0.01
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
