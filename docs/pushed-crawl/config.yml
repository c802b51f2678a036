# The pushed crawl: the compensated crawl (`docs/compensated-crawl/config.yml`) with the
# push's pauses (com_speed_waits, com_speed_lead) and shorter four-foot phases
# (shift_duration), pushed harder, as the best of the 35 trials run of
#   training/search_gait.py docs/compensated-crawl --trials 40 --episodes 40 --seed 1000 \
#     --workers 2 --out out/search-shift --env-kwarg com_speed_waits=true \
#     --env-kwarg com_speed_lead=0.02 --env-kwarg shift_duration=0.02 \
#     --env-kwarg com_speed=0.07 --space shift_duration=0.01:0.1 \
#     --space com_speed=0.06:0.09 --space swing_duration=0.32:0.40 \
#     --space swing_stride=0.13:0.17 --space com_speed_lead=0.012:0.03 \
#     --space com_guard_margin=0.004:0.010 --space "swing_reach[0]=0.085:0.10"
# (trial 26 of its out/search-shift/trials.csv, stopped after trial 34; the values are the
# sampler's, unrounded, so that they replay the trial). Selected on seeds 1000-1039 at
# difficulty 0.4; `training/evaluate.py docs/pushed-crawl --zero-actions` measures it on
# others (`docs/timed-swing-training.md` has its figures).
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
  com_height: 0.11398999042996366
  stance_placing: true
  com_speed: 0.06980614817748501
  swing_touchdown_force: 6.005274016745863
  load_compensation: true
  com_speed_waits: true
  shift_duration: 0.044710061182928654
  com_speed_lead: 0.023656769614489502
