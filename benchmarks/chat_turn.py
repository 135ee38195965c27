"""Where a person waits in ``chatmpc chat``: the start, the text of a turn, and its pictures.

    python benchmarks/chat_turn.py [--env A] [--turns 8] [--starts 3] [--tree PATH ...] [--json PATH]

Each chat runs as a user runs it: a new process on a pseudo-terminal, driven
by pexpect.  For every source tree given (default: this one; give an older
checkout with ``--tree`` to compare, both measured in the same run):

  start     from starting the command to the ``chatmpc>`` prompt, with Trial 1's
            summary shown (``--starts`` new processes, the median reported);
  text      from Enter on a prompt to the trial's summary and the next prompt,
            once the sentence model is loaded (the first prompt waits for it
            and is not counted);
  pictures  from Enter to both pictures (map and clearance) rewritten on disk.

Wall times on a busy machine grow with its load; the CPU time the chat process
itself used (start: up to the prompt; text: per turn, mean) does much less, so
both are printed.

The prompts alternate between keeping away and coming closer, so that θ
changes on every turn.  Reported: median, minimum and maximum of each.
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

_ROOT = Path(__file__).resolve().parents[1]

PROMPTS = [
    "Separate from the vase.",
    "You don't have to be so careful about the toy.",
    "Please approach to the vase.",
    "Too close to the toy.",
    "Keep away from the vase, please.",
    "You can come closer to the toy.",
    "You do not need to care about the vase.",
    "It is too close to the toy.",
]
PROMPT = "chatmpc>"
TRIAL = r"Trial \d+"


def spawn(tree: Path, out: Path, env_name: str):
    import pexpect

    env = {**os.environ, "PYTHONPATH": str(tree), "MPLBACKEND": "Agg", "PROMPT_TOOLKIT_NO_CPR": "1",
           "TERM": "xterm", "COLUMNS": "120"}
    child = pexpect.spawn(sys.executable, ["-m", "chatmpc_cli", "chat", "--env", env_name, "--out", str(out)],
                          cwd=str(out.parent), env=env, encoding="utf-8", timeout=300, dimensions=(50, 120))
    child.delaybeforesend = None     # pexpect sleeps 50 ms before each send by default: not the chat's time
    return child


def cpu_seconds(pid: int) -> float | None:
    """CPU time (user + system) the process has used so far, its children not counted; None off Linux."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
    except OSError:
        return None
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def time_start(tree: Path, tmp: Path, env_name: str, i: int) -> tuple[float, float | None]:
    out = tmp / f"start-{tree.name}-{i}"
    out.mkdir()
    t0 = time.perf_counter()
    child = spawn(tree, out, env_name)
    child.expect("Trial 1 in")
    child.expect_exact(PROMPT)
    elapsed = time.perf_counter() - t0
    cpu = cpu_seconds(child.pid)
    child.sendline("/quit")
    child.expect(["profile saved", "quit"])
    child.expect(__import__("pexpect").EOF)
    child.close()
    return elapsed, cpu


def _pictures(out: Path, env_name: str) -> list[Path]:
    found = sorted(glob.glob(str(out / "**" / f"*map-{env_name}.png"), recursive=True))
    found += sorted(glob.glob(str(out / "**" / f"*clearance-{env_name}.png"), recursive=True))
    return [Path(p) for p in found]


def _stamp(paths: list[Path]) -> list[int]:
    out = []
    for p in paths:
        try:
            out.append(p.stat().st_mtime_ns)
        except OSError:
            out.append(0)
    return out


def time_turns(tree: Path, tmp: Path, env_name: str, turns: int) -> list[dict]:
    out = tmp / f"turns-{tree.name}"
    out.mkdir()
    child = spawn(tree, out, env_name)
    child.expect("Trial 1 in")
    child.expect_exact(PROMPT)
    child.sendline(PROMPTS[-1])                  # waits for the model; not counted
    child.expect(TRIAL)
    child.expect_exact(PROMPT)
    time.sleep(2.0)                              # its pictures finish
    paths = _pictures(out, env_name)
    rows = []
    for k in range(turns):
        before = _stamp(paths)
        cpu0 = cpu_seconds(child.pid)
        t0 = time.perf_counter()
        child.sendline(PROMPTS[k % len(PROMPTS)])
        child.expect(TRIAL)
        child.expect_exact(PROMPT)
        text = time.perf_counter() - t0
        cpu1 = cpu_seconds(child.pid)
        deadline = t0 + 60
        while any(a == b for a, b in zip(_stamp(paths), before)) and time.perf_counter() < deadline:
            time.sleep(0.005)
        rows.append({"prompt": PROMPTS[k % len(PROMPTS)], "text": text, "pictures": time.perf_counter() - t0,
                     "text_cpu": None if cpu0 is None else cpu1 - cpu0})
        time.sleep(0.3)                          # a person reads before typing again
    child.sendline("/quit")
    child.expect(__import__("pexpect").EOF, timeout=120)
    child.close()
    return rows


def stats(values: list[float]) -> dict:
    return {"median": statistics.median(values), "min": min(values), "max": max(values), "samples": values}


def measure(tree: Path, env_name: str, turns: int, starts: int) -> dict:
    with tempfile.TemporaryDirectory(prefix="chatmpc-turn-") as tmp:
        tmp = Path(tmp)
        starts_ = [time_start(tree, tmp, env_name, i) for i in range(starts)]
        rows = time_turns(tree, tmp, env_name, turns)
    cpu = [c for _, c in starts_ if c is not None]
    text_cpu = [r["text_cpu"] for r in rows if r["text_cpu"] is not None]
    return {"tree": str(tree), "environment": env_name, "turns": turns, "start": stats([w for w, _ in starts_]),
            "text": stats([r["text"] for r in rows]), "pictures": stats([r["pictures"] for r in rows]),
            "start_cpu": stats(cpu) if cpu else None,
            "text_cpu_mean": sum(text_cpu) / len(text_cpu) if text_cpu else None, "rows": rows}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--env", default="A", help="environment: A, B or a YAML path (default A)")
    parser.add_argument("--turns", type=int, default=8, help="prompts timed per tree (default 8)")
    parser.add_argument("--starts", type=int, default=3, help="chat starts timed per tree (default 3)")
    parser.add_argument("--tree", type=Path, action="append", default=None,
                        help="source tree whose chat to time (repeatable; default: this one)")
    parser.add_argument("--json", type=Path, default=None, help="also write the results here")
    args = parser.parse_args(argv)
    if args.turns < 1 or args.starts < 1:
        parser.error("--turns and --starts must be at least 1")
    trees = [t.resolve() for t in (args.tree or [_ROOT])]
    results = [measure(tree, args.env, args.turns, args.starts) for tree in trees]
    print(f"chat in environment {args.env}: {args.starts} starts, {args.turns} timed prompts per tree "
          f"(wall seconds, median [min-max]; CPU seconds of the chat process, its children not counted)")
    print(f"load average at the end: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    print(f"{'tree':32s} {'start':>18s} {'text':>18s} {'pictures':>18s} {'start CPU':>10s} {'text CPU':>9s}")
    for r in results:
        cells = [f"{r[k]['median']:.3f} [{r[k]['min']:.2f}-{r[k]['max']:.2f}]" for k in ("start", "text", "pictures")]
        cpu = f"{r['start_cpu']['median']:.2f}" if r["start_cpu"] else "-"
        text_cpu = f"{r['text_cpu_mean']:.3f}" if r["text_cpu_mean"] is not None else "-"
        print(f"{r['tree'][-32:]:32s} " + " ".join(f"{c:>18s}" for c in cells) + f" {cpu:>10s} {text_cpu:>9s}")
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"results": results}, indent=1) + "\n", encoding="utf-8")
        print(f"results: {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
