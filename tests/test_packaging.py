"""The shipped environments and prompts are found from any folder, also from a built wheel."""

from __future__ import annotations

import subprocess
import sys

from chatmpc_cli.environment_file import load_environment, shipped_environments
from conftest import ROOT


def test_shipped_environments_are_the_papers(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert {"A", "B"} <= set(shipped_environments())
    a, b = load_environment("A"), load_environment("B")
    assert a.types == b.types == ("vase", "toy")
    assert a.start == (-5.0, -5.0, 0.0, 0.0) and b.start == (0.0, -10.0, 0.0, 0.0)
    assert [o.position for o in b.obstacles] == [(-1.0, -4.0), (-1.0, -2.0), (1.5, -3.0)]
    assert a.gamma0 == {"vase": 0.4, "toy": 0.4} and a.update_constant == {"vase": 2.0, "toy": 2.0}
    assert a.controller.horizon == 8 and a.controller.dt == 0.2


def test_non_editable_install_finds_its_data(tmp_path):
    target = tmp_path / "site"
    build = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--no-compile", "--target", str(target), str(ROOT)],
        capture_output=True, text=True, timeout=600,
    )
    assert build.returncode == 0, build.stderr[-2000:]
    code = (
        "import chatmpc_cli, chatmpc_cli.environment_file as e, chatmpc_cli.resources as r;"
        "print(chatmpc_cli.__file__); print(e.resolve_environment('A')); print(r.data_path('prompts'));"
        "print(e.load_environment('B').name)"
    )
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    run = subprocess.run(
        [sys.executable, "-c", code], cwd=elsewhere, capture_output=True, text=True,
        env={"PYTHONPATH": str(target), "PATH": "/usr/bin:/bin"}, timeout=120,
    )
    assert run.returncode == 0, run.stderr
    package, env_a, prompts, name = run.stdout.split("\n")[:4]
    assert package.startswith(str(target))
    assert env_a.startswith(str(target)) and env_a.endswith("A.yaml")
    assert prompts.startswith(str(target))
    assert name == "B"
