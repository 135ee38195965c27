"""Wall time of the chatmpc command as a new process.

    python benchmarks/cli_startup.py [--runs 5] [--env A] [--json PATH]

Measures ``chatmpc --help`` and ``chatmpc run --env A --out <new folder>``,
each started ``--runs`` times as a fresh process, and reports the median and
the minimum, next to the bare interpreter start (``python -c pass``) for
scale.  The command is taken from this source tree: ``python -m chatmpc_cli``
when the package has a ``__main__``, else the ``chatmpc`` on PATH.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

_HERE = Path(__file__).resolve().parent
_ROOT = _HERE.parent
if str(_HERE) not in sys.path:
    sys.path.insert(0, str(_HERE))


def chatmpc_command() -> list[str]:
    """How to start the chatmpc command of this tree."""
    if (_ROOT / "chatmpc_cli" / "__main__.py").exists():
        return [sys.executable, "-m", "chatmpc_cli"]
    found = shutil.which("chatmpc")
    if found:
        return [found]
    if (_ROOT / "chatmpc_cli" / "cli.py").exists():
        return [sys.executable, "-c", "import sys; from chatmpc_cli.cli import main; sys.exit(main())"]
    raise SystemExit("no chatmpc command found: neither chatmpc_cli/__main__.py nor chatmpc on PATH")


def _environ() -> dict:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(_ROOT), env.get("PYTHONPATH")) if p)
    return env


def time_command(argv_of_run, runs: int) -> dict:
    """Start the command ``runs`` times; ``argv_of_run(i)`` gives the argv of run i."""
    times = []
    failures = []
    env = _environ()
    for i in range(runs):
        argv = argv_of_run(i)
        t0 = time.perf_counter()
        proc = subprocess.run(argv, capture_output=True, text=True, env=env, cwd=str(_ROOT))
        elapsed = time.perf_counter() - t0
        if proc.returncode != 0:
            failures.append({"returncode": proc.returncode, "stderr": proc.stderr[-2000:]})
        times.append(elapsed)
    return {
        "argv": [str(a) for a in argv_of_run(0)],
        "median_s": statistics.median(times),
        "min_s": min(times),
        "samples": times,
        "failures": failures,
        "ok": not failures,
    }


def main(argv: list[str] | None = None) -> int:
    from controller import machine_info

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5, help="processes started per command (default 5)")
    ap.add_argument("--env", default="A", help="environment for the run command (default A)")
    ap.add_argument("--json", type=Path, help="also write the results as JSON to this file")
    args = ap.parse_args(argv)
    if args.runs < 1:
        ap.error("--runs must be at least 1")

    command = chatmpc_command()
    with tempfile.TemporaryDirectory(prefix="chatmpc-startup-") as tmp:
        results = {
            "python -c pass": time_command(lambda i: [sys.executable, "-c", "pass"], args.runs),
            "chatmpc --help": time_command(lambda i: command + ["--help"], args.runs),
            f"chatmpc run --env {args.env}": time_command(
                lambda i: command + ["run", "--env", args.env, "--out", str(Path(tmp) / f"run{i}")], args.runs
            ),
        }

    report = {"machine": machine_info(), "command": command, "runs": args.runs, "results": results}
    m = report["machine"]
    print(f"Machine: {m['cpu']}, {m['cores']} cores; Python {m['versions']['python']}")
    print(f"Command: {' '.join(command)}   ({args.runs} new processes each)")
    print(f"{'what':<28} {'median s':>9} {'min s':>9}  status")
    for name, r in results.items():
        status = "ok" if r["ok"] else f"FAILED {len(r['failures'])}/{args.runs} (exit {r['failures'][0]['returncode']})"
        print(f"{name:<28} {r['median_s']:>9.3f} {r['min_s']:>9.3f}  {status}")
    for name, r in results.items():
        if not r["ok"]:
            print(f"\n{name} failed; last lines of its error output:\n{r['failures'][0]['stderr']}", file=sys.stderr)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return 0 if all(r["ok"] for r in results.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
