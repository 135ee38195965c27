"""Shared by the hostile battery (tests/test_hostile_*.py): run the real command
line on a case, classify what happened, and tally outcomes per category.

Outcomes: ``accepted`` (exit 0), ``moved aside`` (an unreadable profile backed
up and a fresh one started), ``error`` (exit 1 or 2 with one clean ``error:``
line), ``usage`` (typer's own usage error for an unknown option), ``interrupted``
(Ctrl-C: exit 130, said so), and the ones the battery must never see:
``traceback``, ``hang`` (no exit within the time allowed) and ``messy`` (a
non-zero exit without a clean one-line error).  With ``CHATMPC_BATTERY_LOG``
set to a file, every case appends ``category outcome`` to it, so a run of the
battery can be summed up (``python tests/hostile.py LOG``).
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections import Counter
from contextlib import contextmanager
from pathlib import Path

GOOD_ENV = """\
name: T
start: [-5.0, -5.0, 0.0, 0.0]
goal: [0.0, 0.0]
obstacles:
  - {type: vase, position: [-1.0, -3.0], margin: 0.5}
  - {type: toy,  position: [-3.0, -1.0], margin: 0.5}
"""

_runner: list = []
# hypothesis settings of the battery: the same cases on every run (no example database), no deadline
STABLE = {"deadline": None, "derandomize": True, "database": None}


def record(category: str, outcome: str) -> None:
    log = os.environ.get("CHATMPC_BATTERY_LOG")
    if log:
        with open(log, "a", encoding="utf-8") as f:
            f.write(f"{category}\t{outcome}\n")


def classify(code: int | None, stderr: str, crashed: bool = False) -> str:
    if crashed or "Traceback (most recent call last)" in stderr:
        return "traceback"
    if code is None:
        return "hang"
    if code == 0:
        return "accepted"
    if code == 130 and "interrupted" in stderr:
        return "interrupted"
    if code == 2 and "Usage:" in stderr and "Try '" in stderr:
        return "usage"                              # typer's own usage error: exit 2, usage and the problem
    errors = [line for line in stderr.splitlines() if line.startswith("error:")]
    return "error" if len(errors) == 1 and code in (1, 2) else "messy"


def invoke(category: str, *args, input=None):
    """The command in this process (typer's CliRunner); returns (outcome, result)."""
    from typer.testing import CliRunner

    from chatmpc_cli.cli import app

    if not _runner:
        _runner.append(CliRunner())
    result = _runner[0].invoke(app, [str(a) for a in args], input=input)
    crashed = result.exception is not None and not isinstance(result.exception, SystemExit)
    outcome = classify(result.exit_code, result.stderr, crashed)
    record(category, outcome)
    return outcome, result


def spawn(category: str, *args, input=None, timeout=60, cwd=None):
    """The command as a new process; a case that does not end within ``timeout`` is a hang."""
    try:
        from conftest import this_checkout

        result = subprocess.run([sys.executable, "-m", "chatmpc_cli", *map(str, args)], input=input,
                                capture_output=True, text=True, timeout=timeout, cwd=cwd, env=this_checkout())
    except subprocess.TimeoutExpired as exc:
        record(category, "hang")
        return "hang", exc
    outcome = classify(result.returncode, result.stderr)
    record(category, outcome)
    return outcome, result


def explain(outcome: str, result) -> str:
    """For an assertion message: what the command printed."""
    out = getattr(result, "stdout", "") or ""
    err = getattr(result, "stderr", "") or ""
    exc = getattr(result, "exception", None)
    return f"{outcome}: stdout={out[-600:]!r} stderr={err[-600:]!r} exception={exc!r}"


def clean(outcome: str) -> bool:
    return outcome in ("accepted", "error", "usage", "interrupted")


class _Switch:
    def __init__(self, read_only, writable):
        self.read_only, self.writable = read_only, writable


@contextmanager
def folder_made_read_only(folder: Path):
    """``folder``, with ``read_only()`` and ``writable()`` to switch it for this process.

    Without privileges, chmod does it.  Root writes through permissions, so as root
    the folder is a small tmpfs of its own, remounted read-only (EROFS, as a failing
    disk would give); where mounting is not allowed the test is skipped."""
    import pytest

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    if os.geteuid() != 0:
        try:
            yield _Switch(lambda: folder.chmod(0o555), lambda: folder.chmod(0o755))
        finally:
            folder.chmod(0o755)
        return
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", str(folder)], capture_output=True)
    if mounted.returncode != 0:
        pytest.skip("running as root without permission to mount a read-only file system")

    def remount(how):
        return lambda: subprocess.run(["mount", "-o", f"remount,{how}", str(folder)], check=True, capture_output=True)

    try:
        yield _Switch(remount("ro"), remount("rw"))
    finally:
        subprocess.run(["umount", "-l", str(folder)], capture_output=True)


def summary(log: Path) -> str:
    counts: dict[str, Counter] = {}
    for line in Path(log).read_text(encoding="utf-8").splitlines():
        category, outcome = line.split("\t")
        counts.setdefault(category, Counter())[outcome] += 1
    kinds = ["accepted", "moved aside", "error", "usage", "interrupted", "traceback", "hang", "messy"]
    rows = [f"| category | cases | {' | '.join(kinds)} |", "|---|---:|" + "---:|" * len(kinds)]
    total = Counter()
    for category in sorted(counts):
        c = counts[category]
        total.update(c)
        rows.append(f"| {category} | {sum(c.values())} | " + " | ".join(str(c[k]) for k in kinds) + " |")
    rows.append(f"| all | {sum(total.values())} | " + " | ".join(str(total[k]) for k in kinds) + " |")
    return "\n".join(rows)


if __name__ == "__main__":
    print(summary(Path(sys.argv[1])))
