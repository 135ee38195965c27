"""Smoke runs of the benchmark scripts: they run, write their JSON, and agree on safety.

Nothing is asserted about times.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("casadi")

ROOT = Path(__file__).resolve().parents[1]
BENCH = ROOT / "benchmarks"


def _run(script: str, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(ROOT), env.get("PYTHONPATH")) if p)
    return subprocess.run(
        [sys.executable, str(BENCH / script), *args],
        capture_output=True,
        text=True,
        env=env,
        cwd=str(ROOT),
        timeout=timeout,
    )


def _has_project_controller() -> bool:
    return (ROOT / "chatmpc_cli" / "episode.py").exists() and (ROOT / "chatmpc_cli" / "controller.py").exists()


def _check_side(side: dict) -> None:
    for key in ("steps", "reached_goal", "cost", "min_clearance", "barrier_violations", "timing"):
        assert key in side, key
    for key in ("median_ms", "p90_ms", "samples"):
        assert key in side["timing"], key
    assert side["reached_goal"]
    assert side["barrier_violations"] == 0
    assert side["steps"] > 0
    assert all(c > 0 for c in side["min_clearance"])


def test_reference_reaches_goal_safely(tmp_path):
    out = tmp_path / "reference.json"
    proc = _run("controller.py", "--rounds", "1", "--env", "A", "--theta", "0.4,0.4",
                "--reference-only", "--json", str(out))
    assert proc.returncode == 0, proc.stderr
    report = json.loads(out.read_text())
    assert set(report) >= {"machine", "rounds", "rows"}
    assert set(report["machine"]) >= {"cpu", "cores", "versions"}
    (row,) = report["rows"]
    assert row["env"] == "A" and row["theta"] == {"vase": 0.4, "toy": 0.4}
    _check_side(row["reference"])


@pytest.mark.skipif(not _has_project_controller(), reason="the project's controller is not in this tree")
def test_controller_benchmark_smoke(tmp_path):
    out = tmp_path / "controller.json"
    proc = _run("controller.py", "--rounds", "1", "--env", "A", "--theta", "0.4,0.4", "--json", str(out))
    assert proc.returncode == 0, proc.stderr
    report = json.loads(out.read_text())
    assert set(report) >= {"machine", "rounds", "rows"}
    (row,) = report["rows"]
    for side in ("ours", "reference"):
        _check_side(row[side])
    assert {"iterations_median", "iterations_max"} <= set(row["ours"])
    assert set(row["comparison"]) >= {
        "time_ratio",
        "cost_relative_difference",
        "max_position_distance",
        "common_steps",
        "same_steps",
    }


@pytest.mark.skipif(not _has_project_controller(), reason="the project's controller is not in this tree")
def test_scale_benchmark_smoke(tmp_path):
    """The quick grid: both controllers on random clutter, the same closed loop, a table and a plot."""
    out, picture = tmp_path / "scale.json", tmp_path / "scale.png"
    proc = _run("scale.py", "--quick", "--json", str(out), "--plot", str(picture))
    assert proc.returncode == 0, proc.stderr
    report = json.loads(out.read_text())
    assert [(c["J"], c["N"]) for c in report["cells"]] == [(2, 8), (5, 8)]
    for cell in report["cells"]:
        for side in ("ours", "first", "ipopt"):
            assert {"median", "p90", "max", "steps"} <= set(cell[side])
            assert cell[side]["steps"] > 0
        assert {"ratio_median", "ratio_p90", "worst_over_ipopt_median", "unconverged_steps"} <= set(cell)
        assert cell["differences"] == []          # positions within 1e-3, same steps, no violations
    assert picture.stat().st_size > 0 and "ms per step" in proc.stdout


@pytest.mark.skipif(
    not (ROOT / "chatmpc_cli" / "__main__.py").exists(), reason="the chatmpc command is not in this tree"
)
def test_cli_startup_smoke(tmp_path):
    out = tmp_path / "startup.json"
    proc = _run("cli_startup.py", "--runs", "1", "--json", str(out))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    report = json.loads(out.read_text())
    assert set(report) >= {"machine", "command", "runs", "results"}
    assert set(report["results"]) == {"python -c pass", "chatmpc --help", "chatmpc run --env A"}
    for result in report["results"].values():
        assert result["ok"]
        assert {"median_s", "min_s", "samples"} <= set(result)


def test_chat_turn_benchmark_smoke(tmp_path):
    """One chat start and two timed turns on a pseudo-terminal with the real sentence model: the
    record has the start, the text and the pictures of each turn."""
    pytest.importorskip("pexpect")
    out = tmp_path / "turn.json"
    result = _run("chat_turn.py", "--turns", "2", "--starts", "1", "--json", str(out))
    assert result.returncode == 0, result.stderr[-2000:]
    (data,) = json.loads(out.read_text())["results"]
    assert data["environment"] == "A" and data["turns"] == 2 and len(data["rows"]) == 2
    for part in ("start", "text", "pictures"):
        assert set(data[part]) >= {"median", "min", "max", "samples"}
    assert all(r["pictures"] >= r["text"] > 0 for r in data["rows"])