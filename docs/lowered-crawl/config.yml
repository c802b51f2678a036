# The lowered crawl: the pushed crawl (`docs/pushed-crawl/config.yml`) with its reference COM
# height 8 mm lower (com_height 0.106 m, from the search's 0.114), as the least-falling of
# the heights 0.094, 0.100, 0.103, 0.106, 0.110, 0.114 and 0.122 m on 100 episodes of
#   training/evaluate.py docs/pushed-crawl --zero-actions --episodes 100 --seed 4000 \
#     --workers 2 --env-kwarg com_height=H
# (selected on seeds 4000-4099 at difficulty 0.4; `training/evaluate.py docs/lowered-crawl
# --zero-actions` measures it on others, `docs/timed-swing-training.md` has the figures).
# Everything else is the pushed crawl's, unrounded, so that it replays the search's trial.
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
