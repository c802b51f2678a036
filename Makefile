# Quick start (README): `make demo` sets everything up and runs the main job; `make test`
# sets everything up and runs every test. Both work on a fresh machine with Rust and
# Python 3.11.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.littledog-installed
OUT    ?= out

.PHONY: all setup build test test-rust test-python test-distributed lint demo clean

all: test

$(PY):
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip

# Reinstall whenever the Rust or Python sources or the packaging change.
SOURCES := pyproject.toml Cargo.toml Cargo.lock $(shell find rust python vendor/rapier3d/src -type f \( -name '*.rs' -o -name '*.py' -o -name '*.pyi' -o -name 'Cargo.toml' \))

$(STAMP): $(PY) $(SOURCES)
	$(PY) -m pip install --quiet "maturin>=1.9.4,<2"
	VIRTUAL_ENV=$(abspath $(VENV)) PATH=$(abspath $(VENV))/bin:$$PATH $(VENV)/bin/maturin develop --release --extras test --quiet
	touch $(STAMP)

setup: $(STAMP)

build: setup
	cargo build --release -p littledog

test-rust:
	cargo test --workspace

test-python: setup
	$(PY) -m pytest -q

lint: setup
	vendor/check-patch.sh
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings
	$(VENV)/bin/ruff check python tests training
	$(VENV)/bin/ruff format --check python tests training

test: setup test-rust test-python

# The distributed tests (tests/distributed: RLlib PPO on a real two-node Ray cluster on this
# machine) and the environment suites again, in their own environment: Ray pins gymnasium to
# 1.2.2, the oldest gymnasium littledog supports (`make test` runs the newest).
RAY_VENV  := .venv-ray
RAY_PY    := $(RAY_VENV)/bin/python
RAY_STAMP := $(RAY_VENV)/.littledog-installed

$(RAY_PY):
	$(PYTHON) -m venv $(RAY_VENV)
	$(RAY_PY) -m pip install --quiet --upgrade pip

$(RAY_STAMP): $(RAY_PY) $(SOURCES)
	$(RAY_PY) -m pip install --quiet "maturin>=1.9.4,<2"
	VIRTUAL_ENV=$(abspath $(RAY_VENV)) PATH=$(abspath $(RAY_VENV))/bin:$$PATH $(RAY_VENV)/bin/maturin develop --release --extras training,distributed --quiet
	touch $(RAY_STAMP)

test-distributed: $(RAY_STAMP)
	$(RAY_PY) -m pytest -q -p no:cacheprovider tests/test_envs.py tests/test_reliability.py tests/test_sb3.py tests/distributed

# The demo's short training: the crawl recipe (PPO from scratch on CrawlBrisk-v1, the hybrid
# controller, training/hyperparams/ppo.yml) for DEMO_STEPS of its 1 M steps, at the default
# physics (5 ms steps of five 1 ms substeps of 4 PGS sweeps).
DEMO_STEPS ?= 100000

demo: build
	mkdir -p $(OUT)
	./target/release/littledog urdf --out $(OUT)/littledog.urdf
	./target/release/littledog step --controller hybrid --com-velocity 0.05,0,0
	./target/release/littledog cases --out $(OUT)/cases
	$(PY) -m littledog.cases --plot $(OUT)/cases
	./target/release/littledog cases --conditions paper --replay --out $(OUT)/cases-paper
	$(PY) -m littledog.cases --plot $(OUT)/cases-paper
	$(PY) training/evaluate.py policies/crawl-hybrid --episodes 20 --seed 0 --workers 2 --out $(OUT)/policy
	$(PY) training/train.py --env littledog/CrawlBrisk-v1 --timesteps $(DEMO_STEPS) --seed 0 --name demo-hybrid --runs-dir $(OUT)/runs --eval-freq 0
	$(PY) training/progress.py $(OUT)/runs/demo-hybrid
	@echo "Outputs: $(OUT)/littledog.urdf; the four cases at the hardware gains: $(OUT)/cases/cases.csv and *.png, in the paper's conditions: $(OUT)/cases-paper/ (with the replay);"
	@echo "  the committed policy: $(OUT)/policy/metrics.json, com_path.png, gait.png, speed.png, episode.gif;"
	@echo "  the short training: $(OUT)/runs/demo-hybrid/ (model, monitor.csv, learning_curve.png)"

clean:
	rm -rf $(VENV) $(RAY_VENV) $(OUT) target
