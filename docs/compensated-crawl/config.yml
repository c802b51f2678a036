# The compensated crawl: the searched crawl (`docs/searched-crawl/config.yml`) with the servos'
# load compensation (load_compensation) and the longer strides and smaller margins it stands
# on, as the best of 40 trials of
#   training/search_gait.py docs/searched-crawl --trials 40 --episodes 40 --seed 1000 \
#     --workers 2 --out out/search-lc --env-kwarg load_compensation=true \
#     --env-kwarg swing_stride=0.16 --space swing_stride=0.13:0.20 \
#     --space com_speed=0.04:0.07 --space "swing_reach[0]=0.085:0.10" \
#     --space com_guard_margin=0.004:0.012 --space swing_lift_margin=0.003:0.012 \
#     --space swing_touchdown_force=3:10 --space com_height=0.10:0.12
# (its out/search-lc/best/config.yml, trial 30; the values are the sampler's, unrounded, so
# that they replay the trial). Selected on seeds 1000-1039 at difficulty 0.4;
# `training/evaluate.py docs/compensated-crawl --zero-actions` measures it on others
# (`docs/timed-swing-training.md` has its figures).
env_id: littledog/Crawl-v0
algo: ppo
env_kwargs:
  controller: hybrid
  terrain: rough
  terrain_difficulty: 0.4
  swing_lift_height: 0.05
  swing_lift_margin: 0.003922881176241727
  swing_lift_wait: null
  com_guard_margin: 0.00607009580759365
  com_guard_next_triangle: true
  com_velocity_scale:
  - 0.15
  - 0.2
  - 0.05
  swing_touchdown_speed: 0.2
  capture_point: true
  swing_reach:
  - 0.08575394370240533
  - 0.04
  swing_stride: 0.14187001429094862
  foothold_search: 0.03
  com_centering: true
  swing_duration: 0.4
  com_height: 0.11398999042996366
  stance_placing: true
  com_speed: 0.04887279817066546
  swing_touchdown_force: 6.005274016745863
  load_compensation: true
