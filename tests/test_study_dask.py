"""Studies on real Dask clusters: a scheduler and a worker started as processes, LocalClusters of one
and two workers, an interrupted run resumed, and Ctrl-C.  Everything listens on 127.0.0.1 only."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import chatmpc, this_checkout

ENV = {**this_checkout(), "MPLBACKEND": "Agg"}
STUDY = ("study", "--env", "A", "--env", "B", "--random", "1", "--users", "5", "--budget", "4", "--seed", "3")


def _wait(predicate, seconds: float, what: str):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        value = predicate()
        if value:
            return value
        time.sleep(0.2)
    raise AssertionError(f"timed out after {seconds:g} s waiting for {what}")


def _stop(process: subprocess.Popen) -> None:
    if process.poll() is None:
        try:
            os.killpg(process.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
        try:
            process.wait(15)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait(15)


@pytest.fixture(scope="module")
def scheduler(tmp_path_factory):
    """``dask scheduler`` and one ``dask worker`` (one thread, no dashboard) on 127.0.0.1."""
    folder = tmp_path_factory.mktemp("dask")
    address_file = folder / "scheduler.json"
    log = open(folder / "dask.log", "w")
    processes = []
    try:
        processes.append(subprocess.Popen(
            [sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
             "--scheduler-file", str(address_file)],
            cwd=folder, env=ENV, stdout=log, stderr=subprocess.STDOUT, start_new_session=True))
        _wait(lambda: address_file.exists() and address_file.stat().st_size > 0, 60, "the scheduler")
        address = json.loads(address_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        processes.append(subprocess.Popen(
            [sys.executable, "-m", "dask", "worker", address, "--nthreads", "1", "--nworkers", "1",
             "--no-dashboard", "--host", "127.0.0.1", "--local-directory", str(folder / "worker"),
             "--death-timeout", "60"],
            cwd=folder, env=ENV, stdout=log, stderr=subprocess.STDOUT, start_new_session=True))
        from distributed import Client

        with Client(address, timeout=30) as client:
            client.wait_for_workers(1, timeout=90)
        yield address
    finally:
        for p in reversed(processes):
            _stop(p)
        log.close()


def test_a_scheduler_and_worker_and_two_local_workers_give_the_in_process_json(tmp_path, scheduler):
    """The real interpreter on every worker; the same seed gives the same record wherever it ran."""
    runs = {"here": (), "scheduler": ("--scheduler", scheduler), "two": ("--workers", "2")}
    records = {}
    for name, extra in runs.items():
        result = chatmpc(*STUDY, "--out", tmp_path / name, "--json", tmp_path / f"{name}.json", *extra,
                         cwd=tmp_path, timeout=600)
        assert result.returncode == 0, result.stderr
        records[name] = (tmp_path / f"{name}.json").read_bytes()
    assert records["scheduler"] == records["here"]
    assert records["two"] == records["here"]
    record = json.loads(records["here"])
    assert [u["index"] for u in record["users"]] == list(range(5))
    assert sum(r["prompts"] for r in record["summary"] if r["environment"] == "all") > 0
    runs_logged = [json.loads(line) for line in (tmp_path / "two" / "runs.jsonl").read_text().splitlines()]
    assert runs_logged[0]["workers"] == 2 and runs_logged[0]["users"] == 5
    from distributed import Client

    with Client(scheduler, timeout=30) as client:     # the worker loaded the model once, for every task
        loaded = client.run(lambda: sorted(map(str, __import__("chatmpc_cli.study_dask").study_dask._INTERPRETERS)))
    assert list(loaded.values()) == [["None"]]


def _study_process(out: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "chatmpc_cli", *ORACLE, "--out", str(out), *extra],
                            cwd=out.parent, env=ENV,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)


def _lines(path: Path) -> int:
    return path.read_bytes().count(b"\n") if path.exists() else 0


ORACLE = ("study", "--env", "A", "--env", "B", "--users", "20", "--budget", "3", "--oracle", "--seed", "5")


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The record of the oracle study run whole, in process."""
    folder = tmp_path_factory.mktemp("whole")
    result = chatmpc(*ORACLE, "--out", folder / "s", "--json", folder / "whole.json", cwd=folder, timeout=600)
    assert result.returncode == 0, result.stderr
    return (folder / "whole.json").read_bytes()


def test_a_killed_study_resumes_and_gives_the_same_record(tmp_path, reference):
    out = tmp_path / "killed"
    process = _study_process(out)
    try:
        _wait(lambda: _lines(out / "users.jsonl") >= 3 or process.poll() is not None, 120, "three users")
        assert process.poll() is None, "the study finished before it could be killed"
        os.killpg(process.pid, signal.SIGKILL)
        process.wait(30)
    finally:
        _stop(process)
    kept = _lines(out / "users.jsonl")
    assert 3 <= kept < 20
    with open(out / "users.jsonl", "ab") as f:                  # a line cut short by the kill
        f.write(b'{"index": 19, "environment": "B", "theta_')
    resumed = chatmpc(*ORACLE, "--out", out, "--resume", "--json", tmp_path / "resumed.json", cwd=tmp_path,
                      timeout=600)
    assert resumed.returncode == 0, resumed.stderr
    assert f"resuming {out}: {kept} of 20 users already done" in resumed.stdout.replace("\n", " ")
    assert (tmp_path / "resumed.json").read_bytes() == reference


def _hold_port(port: int):
    """A socket listening on 127.0.0.1:port, or None when something else holds it already."""
    import socket

    held = socket.socket()
    try:
        held.bind(("127.0.0.1", port))
        held.listen()
    except OSError:
        held.close()
        return None
    return held


def test_ctrl_c_keeps_the_finished_users_and_shuts_the_cluster_down(tmp_path):
    """Dask's usual port 8787 is held meanwhile: the cluster must neither need it nor warn."""
    out = tmp_path / "stopped"
    held = _hold_port(8787)
    process = _study_process(out, "--workers", "1")
    try:
        _wait(lambda: _lines(out / "users.jsonl") >= 2 or process.poll() is not None, 180, "two users")
        assert process.poll() is None, "the study finished before Ctrl-C"
        os.killpg(process.pid, signal.SIGINT)                   # as a terminal does: the whole group
        _, stderr = process.communicate(timeout=90)
    finally:
        _stop(process)
        if held is not None:
            held.close()
    assert process.returncode == 130, stderr
    assert "interrupted:" in stderr and "--resume continues" in stderr and "Traceback" not in stderr
    assert "8787" not in stderr, stderr
    kept = [json.loads(line) for line in (out / "users.jsonl").read_text().splitlines()]
    assert len(kept) >= 2 and len({u["index"] for u in kept}) == len(kept)

    def group_gone():
        try:
            os.killpg(process.pid, 0)
        except ProcessLookupError:
            return True
        return False

    _wait(group_gone, 30, "the cluster's processes to end")


def test_a_worker_killed_mid_study_loses_nothing(tmp_path, reference):
    """SIGKILL one of two local workers while users are running: its nanny starts a new
    worker, the lost task runs again, and the record is the in-process one."""
    import psutil

    out = tmp_path / "dead"
    process = _study_process(out, "--workers", "2")
    try:
        _wait(lambda: _lines(out / "users.jsonl") >= 2 or process.poll() is not None, 180, "two users")
        assert process.poll() is None, "the study finished before a worker could be killed"
        workers = [p for p in psutil.Process(process.pid).children(recursive=True)
                   if "spawn_main" in " ".join(p.cmdline())]
        assert len(workers) == 2
        workers[0].kill()
        _, stderr = process.communicate(timeout=300)
    finally:
        _stop(process)
    assert process.returncode == 0, stderr
    again = chatmpc(*ORACLE, "--out", out, "--resume", "--json", tmp_path / "dead.json", cwd=tmp_path, timeout=600)
    assert again.returncode == 0 and "20 of 20 users already done" in again.stdout.replace("\n", " ")
    assert (tmp_path / "dead.json").read_bytes() == reference
