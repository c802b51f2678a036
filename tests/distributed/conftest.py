"""A real Ray cluster on this machine for the distributed tests (``make test-distributed``).

Two nodes, each its own ``ray start --block`` process in its own session, both on 127.0.0.1
(Ray names a node by the host's address): the head (1 CPU, custom resource ``head_node``) and a
worker (1 CPU, custom resource ``sim_node``), with ports of their own so that nothing collides
with another Ray on the machine. At the end each ``ray start`` is sent SIGTERM, which stops the
processes it started, and its process group must then be empty: nothing of the cluster is left
running, and no other Ray instance on the machine is touched (no ``ray stop``).

The cluster uses Ray's token authentication with a token of its own (``RAY_AUTH_MODE=token``,
``RAY_AUTH_TOKEN``, set in this process's environment for the session, so that its nodes and
every driver started from here share it): Ray 2.61 refuses to start a node without a token
where token authentication is on, as it was on this machine's network on 2026-12-15.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

RAY = str(Path(sys.executable).with_name("ray"))
#: How long a node may take to join, and a `ray start` to stop after SIGTERM, s.
START_TIMEOUT_S = 180
STOP_TIMEOUT_S = 60
#: How long one driver may take to connect and list the nodes before it counts as "not up
#: yet", s.
PROBE_TIMEOUT_S = 30


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _start(args: list[str], log: Path) -> subprocess.Popen:
    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    return subprocess.Popen(
        [RAY, "start", "--block", "--node-ip-address=127.0.0.1", "--disable-usage-stats", *args],
        stdout=log.open("w"),
        stderr=subprocess.STDOUT,
        env=env,
        start_new_session=True,
    )


def _nodes(address: str) -> list[dict]:
    """The cluster's live nodes, asked of a fresh driver process (this one stays out of Ray);
    none while the head cannot be reached yet. A driver started while the head was still
    coming up has hung in ``ray.init`` for a whole minute (a CI run on this machine): after
    :data:`PROBE_TIMEOUT_S` that counts as not up yet, and the caller asks again until its own
    deadline."""
    code = (
        f"import json, ray; ray.init(address={address!r}, log_to_driver=False); "
        "print(json.dumps([n for n in ray.nodes() if n['Alive']], default=str))"
    )
    try:
        out = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, timeout=PROBE_TIMEOUT_S
        )
    except subprocess.TimeoutExpired:
        return []
    return json.loads(out.stdout.strip().splitlines()[-1]) if out.returncode == 0 else []


def _stop(proc: subprocess.Popen) -> None:
    proc.send_signal(signal.SIGTERM)
    try:
        proc.wait(STOP_TIMEOUT_S)
    except subprocess.TimeoutExpired as e:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        raise AssertionError(
            f"ray start (pid {proc.pid}) did not stop within {STOP_TIMEOUT_S} s"
        ) from e


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


@pytest.fixture(scope="session")
def ray_cluster():
    """{"address", "head_pid", "worker_pid", "logs"} of a running two-node cluster."""
    saved = {k: os.environ.get(k) for k in ("RAY_AUTH_MODE", "RAY_AUTH_TOKEN")}
    os.environ["RAY_AUTH_MODE"] = "token"
    os.environ["RAY_AUTH_TOKEN"] = secrets.token_hex(32)
    temp = Path(tempfile.mkdtemp(prefix="ray-ld-", dir="/tmp"))  # short: Ray's socket paths
    port = _free_port()
    address = f"127.0.0.1:{port}"
    head = _start(
        [
            "--head",
            f"--port={port}",
            "--num-cpus=1",
            '--resources={"head_node": 1}',
            "--include-dashboard=false",
            f"--ray-client-server-port={_free_port()}",
            f"--dashboard-agent-listen-port={_free_port()}",
            f"--temp-dir={temp}",
        ],
        temp / "head.log",
    )
    procs = [head]
    try:
        deadline = time.monotonic() + START_TIMEOUT_S
        while not _nodes(address):
            assert head.poll() is None, (temp / "head.log").read_text()
            assert time.monotonic() < deadline, "the head node did not come up"
            time.sleep(1)
        worker = _start(
            [
                f"--address={address}",
                "--num-cpus=1",
                '--resources={"sim_node": 1}',
                f"--dashboard-agent-listen-port={_free_port()}",
            ],
            temp / "worker.log",
        )
        procs.append(worker)
        while len(_nodes(address)) < 2:
            assert worker.poll() is None, (temp / "worker.log").read_text()
            assert time.monotonic() < deadline, "the worker node did not join"
            time.sleep(1)
        yield {"address": address, "head_pid": head.pid, "worker_pid": worker.pid, "logs": temp}
    finally:
        errors = []
        for proc in reversed(procs):  # the worker first, then the head (and its GCS)
            try:
                _stop(proc)
            except AssertionError as e:
                errors.append(str(e))
        left = [p.pid for p in procs if _group_alive(p.pid)]
        for pgid in left:
            os.killpg(pgid, signal.SIGKILL)
        shutil.rmtree(temp, ignore_errors=True)
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
        assert not errors, errors
        assert not left, f"processes of the cluster outlived it (process groups {left})"
