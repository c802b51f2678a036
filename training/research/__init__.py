"""One-off research tools and analyses behind the docs, apart from the user's entry points in
``training/`` (train, evaluate, compare, progress, RLlib): fall analysis (``falls``), the
episodes' research analyses (``analyses``), a step-by-step episode trace (``episode_trace``), a
search of a configuration's reference-gait options (``search_gait``) and the trainers'
throughput benchmarks (``scaling_bench``, ``zoo_vs_native``). Run a tool as
``python training/research/NAME.py``; each puts ``training/`` on the path for its siblings.
"""
