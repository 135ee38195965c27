"""Where our slow steps on random clutter come from: what each step did, the slowest tenth apart.

    python benchmarks/scale_steps.py [--J 2,5] [--N 8] [--seeds 5] [--show 8]

For every environment of ``scale.py``'s cells (the same clutter) the
controller runs two episodes (a fresh controller, then again), and every step
records, on the CPU time of the thread: its time, the Clarabel solves (rows,
softened, no solution, time), the SCP iterations, Newton's tries (answered or
not, time) and the working set's growth rounds.  Printed per cell: the slowest
tenth of the steps (those at or above the p90) against the rest, as means per
step, and the slowest steps one by one with the step index k in its episode
(k = 0 starts from rest).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

_HERE = Path(__file__).resolve().parent
for _p in (str(_HERE.parent), str(_HERE)):
    if _p not in sys.path:
        sys.path.insert(0, _p)

from scale import GAMMA, _numbers, clutter  # noqa: E402

from chatmpc_cli.controller import Controller  # noqa: E402
from chatmpc_cli.episode import run_episode  # noqa: E402


def _recorded(controller: Controller) -> list[dict]:
    """Wrap the controller's step, its subproblem's solve, Newton and the working-set growth."""
    steps, now = [], {}

    def wrap(owner, name, record):
        inner = getattr(owner, name)

        def wrapped(*args, **kwargs):
            t0 = time.thread_time()
            out = inner(*args, **kwargs)
            record(args, kwargs, out, time.thread_time() - t0)
            return out

        setattr(owner, name, wrapped)

    wrap(controller.subproblem, "solve", lambda a, k, out, t: now["solves"].append(
        (len(a[1]), bool(k.get("soft")), out is None, t)))
    if controller.refinement is not None:
        wrap(controller.refinement.newton, "solve", lambda a, k, out, t: now["newton"].append((out is not None, t)))
    wrap(controller, "_grown", lambda a, k, out, t: now.__setitem__("rounds", now["rounds"] + 1))
    inner_step = controller.step

    def step(*args, **kwargs):
        now.update(solves=[], newton=[], rounds=0)
        t0 = time.thread_time()
        result = inner_step(*args, **kwargs)
        steps.append({**now, "ms": 1e3 * (time.thread_time() - t0), "iterations": result.iterations,
                      "converged": result.converged})
        return result

    controller.step = step
    return steps


def cell_steps(J: int, N: int, seeds: int) -> list[dict]:
    """Every step of both episodes on each seed, with its seed, episode and index k."""
    out = []
    for seed in range(seeds):
        env = clutter(J, N, seed)
        controller = Controller(env)
        steps = _recorded(controller)
        for episode in ("first", "second"):
            steps.clear()
            run_episode(env, {"obstacle": GAMMA}, controller=controller)
            out += [{**s, "seed": seed, "episode": episode, "k": k, "K": len(steps)} for k, s in enumerate(steps)]
    return out


def _means(steps: list[dict]) -> str:
    def mean(f):
        return np.mean([f(s) for s in steps]) if steps else 0.0

    return (f"{len(steps)} steps: {mean(lambda s: s['ms']):.2f} ms, {mean(lambda s: len(s['solves'])):.2f} solves "
            f"({mean(lambda s: 1e3 * sum(t for *_, t in s['solves'])):.2f} ms, "
            f"{mean(lambda s: sum(f for _, _, f, _ in s['solves'])):.2f} with no solution, "
            f"{mean(lambda s: sum(soft for _, soft, _, _ in s['solves'])):.2f} softened), "
            f"{mean(lambda s: s['iterations']):.2f} SCP iterations, {mean(lambda s: len(s['newton'])):.2f} Newton "
            f"tries ({mean(lambda s: sum(ok for ok, _ in s['newton'])):.2f} answered, "
            f"{mean(lambda s: 1e3 * sum(t for _, t in s['newton'])):.2f} ms), "
            f"{mean(lambda s: s['rounds']):.2f} growth rounds, {mean(lambda s: s['k'] < 3):.2f} within k < 3")


def report(J: int, N: int, steps: list[dict], show: int) -> None:
    ms = np.array([s["ms"] for s in steps])
    p90 = float(np.percentile(ms, 90))
    print(f"J = {J}, N = {N}: median {np.median(ms):.2f}, p90 {p90:.2f}, max {ms.max():.1f} ms")
    print(f"  slowest tenth, {_means([s for s in steps if s['ms'] >= p90])}")
    print(f"  the rest,      {_means([s for s in steps if s['ms'] < p90])}")
    for s in sorted(steps, key=lambda s: -s["ms"])[:show]:
        solves = " ".join(f"{c}{'s' if soft else ''}{'x' if failed else ''}:{1e3 * t:.1f}"
                          for c, soft, failed, t in s["solves"])
        newton = " ".join(f"{'ok' if ok else 'no'}:{1e3 * t:.1f}" for ok, t in s["newton"])
        print(f"  {s['ms']:6.1f} ms  seed {s['seed']} {s['episode']:6} k {s['k']:3}/{s['K']}  "
              f"SCP {s['iterations']:2}{'' if s['converged'] else ' (cap)'}  rounds {s['rounds']}  "
              f"Newton [{newton}]  solves [{solves}]")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--J", type=_numbers, default=(2, 5, 10), help="obstacle counts (default 2,5,10)")
    ap.add_argument("--N", type=_numbers, default=(8,), help="horizons (default 8)")
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--show", type=int, default=8, help="slowest steps listed per cell (default 8)")
    args = ap.parse_args(argv)
    print("solves: rows, s softened, x no solution, then ms; Newton: answered or not, ms")
    for N in args.N:
        for J in args.J:
            report(J, N, cell_steps(J, N, args.seeds), args.show)
    return 0


if __name__ == "__main__":
    sys.exit(main())
