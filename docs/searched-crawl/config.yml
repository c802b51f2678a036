# The searched crawl: the timed reference crawl (`docs/timed-reference-crawl/config.yml`) with
# stance_placing, a steady COM push (com_speed), the touch-down by load
# (swing_touchdown_force) and longer strides on a longer reach, as the best of 40 trials of
#   training/search_gait.py docs/timed-reference-crawl --trials 40 --episodes 40 --seed 1000 \
#     --workers 2 --out out/search-long --env-kwarg stance_placing=true \
#     --env-kwarg com_speed=0.045 --env-kwarg swing_touchdown_force=5.0 \
#     --env-kwarg swing_stride=0.14 --env-kwarg "swing_reach=[0.08,0.04]" \
#     --space swing_stride=0.12:0.17 --space "swing_reach[0]=0.07:0.09" \
#     --space swing_touchdown_force=3:10 --space com_speed=0.035:0.06 \
#     --space swing_lift_margin=0.005:0.015
# (its out/search-long/best/config.yml, trial 38; the values are the sampler's, unrounded, so
# that they replay the trial). Selected on seeds 1000-1039 at difficulty 0.4;
# `training/evaluate.py docs/searched-crawl --zero-actions` measures it on others
# (`docs/timed-swing-training.md` has its figures).
env_id: littledog/Crawl-v0
algo: ppo
env_kwargs:
  controller: hybrid
  terrain: rough
  terrain_difficulty: 0.4
  swing_lift_height: 0.05
  swing_lift_margin: 0.006778638289082752
  swing_lift_wait: null
  com_guard_margin: 0.01
  com_guard_next_triangle: true
  com_velocity_scale:
  - 0.15
  - 0.2
  - 0.05
  swing_touchdown_speed: 0.2
  capture_point: true
  swing_reach:
  - 0.08835334847105014
  - 0.04
  swing_stride: 0.1268787550348546
  foothold_search: 0.03
  com_centering: true
  swing_duration: 0.4
  com_height: 0.11
  stance_placing: true
  com_speed: 0.0438462311756126
  swing_touchdown_force: 6.1172845728210445
