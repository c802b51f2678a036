"""The reference crawls' flat (version 0) configurations that ``docs/*-crawl/config.yml`` held
before the gait presets replaced them (git has the files, with how each was chosen:
``git show 7b5b111:docs/long-crawl/config.yml``), each written as the one it was searched or
changed from: the bases the option tests of ``test_envs.py`` and ``test_terrain.py`` step.
``reference``, ``timed-reference`` and ``long`` are :data:`littledog.gaits.REFERENCE`,
``TIMED`` and, unrounded, ``LONG`` (``test_config.py``)."""

#: The static crawl's gate, guard and search (the gait keywords of ``policies/crawl-static-wip``).
STATIC = {
    "swing_lift_height": 0.05,
    "swing_lift_margin": 0.01,
    "swing_lift_wait": None,
    "com_guard_margin": 0.01,
    "com_guard_next_triangle": True,
    "swing_touchdown_speed": 0.2,
}
#: The rocks at difficulty 0.4 with the COM action's scale the crawls ran with.
ROUGH = {
    "controller": "hybrid",
    "terrain": "rough",
    "terrain_difficulty": 0.4,
    "com_velocity_scale": [0.15, 0.2, 0.05],
}

CRAWLS = {}
CRAWLS["reference"] = {
    **ROUGH,
    **STATIC,
    "capture_point": True,
    "swing_reach": [0.06, 0.04],
    "swing_stride": 0.1,
    "foothold_search": 0.03,
}
#: The reference crawl with the timed swing, the COM shift and an 11 cm COM height.
CRAWLS["timed-reference"] = {
    **CRAWLS["reference"],
    "com_centering": True,
    "swing_duration": 0.4,
    "com_height": 0.11,
}
#: The timed reference crawl with stance placing, a steady push and the touch-down by load,
#: as training/research/search_gait.py's best of 40 trials.
CRAWLS["searched"] = {
    **CRAWLS["timed-reference"],
    "swing_lift_margin": 0.006778638289082752,
    "swing_reach": [0.08835334847105014, 0.04],
    "swing_stride": 0.1268787550348546,
    "stance_placing": True,
    "com_speed": 0.0438462311756126,
    "swing_touchdown_force": 6.1172845728210445,
}
#: The searched crawl with load compensation, longer strides and smaller margins (the best
#: of 40 trials).
CRAWLS["compensated"] = {
    **CRAWLS["searched"],
    "swing_lift_margin": 0.003922881176241727,
    "com_guard_margin": 0.00607009580759365,
    "swing_reach": [0.08575394370240533, 0.04],
    "swing_stride": 0.14187001429094862,
    "com_height": 0.11398999042996366,
    "com_speed": 0.04887279817066546,
    "swing_touchdown_force": 6.005274016745863,
    "load_compensation": True,
}
#: The compensated crawl with the push's pauses and shorter shifts, pushed harder (trial 26 of 35).
CRAWLS["pushed"] = {
    **CRAWLS["compensated"],
    "com_guard_margin": 0.0050039832066793325,
    "swing_reach": [0.0878690608296412, 0.04],
    "swing_stride": 0.14626695703499693,
    "swing_duration": 0.3955355805381345,
    "com_speed": 0.06980614817748501,
    "com_speed_waits": True,
    "shift_duration": 0.044710061182928654,
    "com_speed_lead": 0.023656769614489502,
}
#: The pushed crawl 8 mm lower.
CRAWLS["lowered"] = {**CRAWLS["pushed"], "com_height": 0.106}
#: The lowered crawl, its footholds 1 cm wider on each side.
CRAWLS["wide"] = {**CRAWLS["lowered"], "swing_widening": 0.01}
#: The wide crawl, its footholds 1 cm longer, with a 13.8 cm stride.
CRAWLS["long"] = {**CRAWLS["wide"], "swing_stride": 0.138, "swing_lengthening": 0.01}
