"""Shared fixtures: the shipped environments and one controller per environment."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from chatmpc_cli.controller import Controller
from chatmpc_cli.environment_file import load_environment

ROOT = Path(__file__).resolve().parents[1]
PAPER_TRIALS = [
    {"vase": 0.4, "toy": 0.4},   # Trial 1: no prompt
    {"vase": 0.2, "toy": 0.4},   # Trial 2: "Separate from the vase."
    {"vase": 0.2, "toy": 0.8},   # Trial 3: "You don't have to be so careful about the toy."
]


@pytest.fixture(scope="session", params=["A", "B"])
def paper_env(request):
    return load_environment(request.param)


@pytest.fixture(scope="session")
def controllers():
    cache = {}

    def get(env):
        if env.source not in cache:
            cache[env.source] = Controller(env)
        return cache[env.source]

    return get


def this_checkout() -> dict:
    """The environment of a new process that runs this checkout's chatmpc_cli, not an installed one."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(ROOT), env.get("PYTHONPATH")) if p)
    return env


def chatmpc(*args, cwd=None, input=None, timeout=300):
    """Run the chatmpc command line as a new process; returns the CompletedProcess."""
    return subprocess.run(
        [sys.executable, "-m", "chatmpc_cli", *map(str, args)],
        env=this_checkout(),
        cwd=cwd,
        input=input,
        capture_output=True,
        text=True,
        timeout=timeout,
    )
