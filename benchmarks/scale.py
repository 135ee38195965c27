"""Controller speed as the room fills up: random clutter, ours against IPOPT.

    python benchmarks/scale.py [--quick] [--seeds 3] [--json PATH] [--plot PATH]
                               [--J 2,5] [--N 8,16] [--compare before:newton=False]
                               [--compare "before:source='/path/to/checkout'"]

Every cell of the grid J obstacles x horizon N (J in 2, 5, 10, 20, 40 and N in
8, 16, 32; ``--quick``: J in 2, 5 and N = 8, one seed) is measured on
``--seeds`` random environments.  Each is clutter of J obstacles (margin 0.3,
gamma 0.3 for every one) between the start (-L, -L), L = max(6, 1.3 sqrt J),
and the goal (0, 0), none closer than 0.5 to the margin of the start or the
goal.  For every environment both controllers are built once (untimed; our
construction time is reported apart) and run the same closed loop (one untimed
run on another environment first keeps the process's first calls out):

1. ours, the first episode of the fresh controller ("first"),
2. the exact NMPC on CasADi + IPOPT (``reference_casadi.py``, warm-started),
3. ours again, the controller's second episode ("ours").

Reported per cell, over all steps of all seeds, in ms per step: median, p90
and max of ours and of IPOPT, the ratios ours / IPOPT of the medians and of
the p90s, the first episode's median / p90 / max, and the largest step of
either episode of ours as a multiple of IPOPT's median.  The closed loops are
compared: positions within 1e-3 at every step, the same number of steps, no
barrier violation on either side; any difference is listed under the table.

``--compare LABEL:KEY=VALUE,...`` also runs controllers of ours built with
other keyword arguments on the same environments, in the same run (each its
first episode before IPOPT's, its second after), and prints a table for each.
The key ``source`` names a directory holding another ``chatmpc_cli`` (a
checkout of an earlier commit, say): that variant is its controller, so a
change is measured before and after in one run.
"""

from __future__ import annotations

import argparse
import ast
import json
import sys
import time
from pathlib import Path

import numpy as np

_HERE = Path(__file__).resolve().parent
for _p in (str(_HERE.parent), str(_HERE)):
    if _p not in sys.path:
        sys.path.insert(0, _p)

from chatmpc_cli.environment_file import parse_environment  # noqa: E402
from scale_report import markdown_table, plot, print_table, variant_reports  # noqa: E402
from scale_sources import controller_class  # noqa: E402

GRID_J = (2, 5, 10, 20, 40)
GRID_N = (8, 16, 32)
MARGIN = 0.3
GAMMA = 0.3
CLEAR = 0.5            # no obstacle margin within this of the start or the goal
MAX_STEPS = 120
POSITION_TOLERANCE = 1e-3


def clutter(J: int, N: int, seed: int):
    """J obstacles (margin 0.3) scattered between the start (-L, -L) and the goal (0, 0)."""
    rng = np.random.default_rng([J, N, seed % 2**32])
    L = max(6.0, 1.3 * np.sqrt(J))
    start, goal = np.array([-L, -L]), np.zeros(2)
    obstacles = []
    while len(obstacles) < J:
        p = rng.uniform(-L - 0.5, 0.5, 2)
        if min(np.linalg.norm(p - start), np.linalg.norm(p - goal)) > MARGIN + CLEAR:
            obstacles.append({"type": "obstacle", "position": [float(p[0]), float(p[1])], "margin": MARGIN})
    data = {
        "name": f"clutter J={J} N={N} seed={seed}",
        "start": [-L, -L, 0.0, 0.0],
        "goal": [0.0, 0.0],
        "obstacles": obstacles,
        "controller": {"horizon": N, "max_steps": MAX_STEPS},
        "personalization": {"gamma0": GAMMA},
    }
    return parse_environment(data, source="<clutter>")


def _timed(controller, clock):
    """Record every step's time on ``clock`` (the thread's CPU time, say) as well."""
    step, controller.clock_seconds = controller.step, []

    def timed_step(*args, **kwargs):
        t0 = clock()
        result = step(*args, **kwargs)
        controller.clock_seconds.append(clock() - t0)
        return result

    controller.step = timed_step
    return controller


def run_environment(env, clock=None, variants=None) -> dict:
    """Both controllers built once; ours first (fresh), IPOPT, ours again.

    With ``clock`` (time.thread_time) both are timed on it instead of the wall clock.
    ``variants``: label -> keyword arguments of further controllers of ours, run the same way
    (each its first episode before IPOPT, its second after) for a comparison in the same run.
    """
    from reference_casadi import ReferenceController, barrier_violations, run_reference_episode

    gamma = {"obstacle": GAMMA}
    gamma_vec = env.gamma_vector(gamma)
    reference = ReferenceController(env)
    if clock is not None:
        reference.clock = clock
    controllers, out = {}, {}
    for label, kwargs in {"ours": {}, **(variants or {})}.items():
        Controller, kwargs = controller_class(kwargs)
        t0 = time.perf_counter()
        controllers[label] = Controller(env, **kwargs)
        out[label] = {"build_seconds": time.perf_counter() - t0, "differences": []}
        if clock is not None:
            _timed(controllers[label], clock)
    episodes = {}
    for label, controller in controllers.items():
        episodes[label, "first"] = _episode(env, gamma, controller)
    ref = run_reference_episode(env, gamma, controller=reference)
    for label, controller in controllers.items():
        episodes[label, "ours"] = _episode(env, gamma, controller)
    for (label, which), (episode, seconds) in episodes.items():
        side = out[label]
        side[which] = np.asarray(seconds)
        side[f"{which}_iterations"] = episode.iterations
        converged = getattr(episode, "converged", None)          # None: a controller that does not say
        side[f"{which}_unconverged"] = None if converged is None else int(np.sum(~np.asarray(converged)))
        note = _compare(episode, ref, barrier_violations(env, episode.states, gamma_vec))
        if note:
            side["differences"].append(f"{env.name}, {which} episode: {note}")
    for side in out.values():
        side.update({"ipopt": ref["step_seconds"], "ipopt_steps": ref["steps"],
                     "stuck": [] if ref["reached_goal"] or episodes["ours", "first"][0].reached_goal else [env.name]})
        if ref["barrier_violations"]:
            side["differences"].append(f"{env.name}: IPOPT {ref['barrier_violations']} violations")
    return out


def _episode(env, gamma, controller):
    """One episode and the times of its steps (on the benchmark's clock when it has one)."""
    from chatmpc_cli.episode import run_episode

    if hasattr(controller, "clock_seconds"):
        controller.clock_seconds.clear()
    episode = run_episode(env, gamma, controller=controller)
    return episode, list(getattr(controller, "clock_seconds", episode.step_seconds))


def _compare(episode, ref: dict, violations: int) -> str:
    notes = []
    if episode.steps != ref["steps"]:
        notes.append(f"{episode.steps} steps against IPOPT's {ref['steps']}")
    common = min(len(episode.states), len(ref["states"]))
    gap = float(np.max(np.linalg.norm(episode.states[:common, :2] - ref["states"][:common, :2], axis=1)))
    if gap > POSITION_TOLERANCE:
        notes.append(f"positions differ by up to {gap:.1e}")
    if violations:
        notes.append(f"{violations} barrier violations")
    if episode.reached_goal != ref["reached_goal"]:
        notes.append("goal reached by " + ("ours" if episode.reached_goal else "IPOPT") + " only")
    if notes:
        notes.append(f"closed-loop cost {episode.cost:.2f}, IPOPT's {ref['cost']:.2f}")
    return "; ".join(notes)


def _stats(seconds) -> dict:
    ms = 1e3 * np.concatenate([np.asarray(s, float) for s in seconds])
    return {"median": float(np.median(ms)), "p90": float(np.percentile(ms, 90)), "max": float(np.max(ms)),
            "steps": int(ms.size)}


def run_cell(J: int, N: int, seeds: int, clock=None, variants=None) -> dict:
    """The cell's figures for ours; under "variants", the same for each variant, on the same runs."""
    runs = [run_environment(clutter(J, N, seed), clock, variants) for seed in range(seeds)]
    cell = _cell(J, N, seeds, [r["ours"] for r in runs])
    if variants:
        cell["variants"] = {label: _cell(J, N, seeds, [r[label] for r in runs]) for label in variants}
    return cell


def _cell(J: int, N: int, seeds: int, runs: list[dict]) -> dict:
    cell = {"J": J, "N": N, "seeds": seeds}
    for key in ("ours", "first", "ipopt"):
        cell[key] = _stats([r[key] for r in runs])
    ipopt, ours, first = cell["ipopt"], cell["ours"], cell["first"]
    cell["ratio_median"] = ours["median"] / ipopt["median"]
    cell["ratio_p90"] = ours["p90"] / ipopt["p90"]
    cell["first_ratio_median"] = first["median"] / ipopt["median"]
    cell["first_ratio_p90"] = first["p90"] / ipopt["p90"]
    cell["worst_over_ipopt_median"] = max(ours["max"], first["max"]) / ipopt["median"]
    iterations = np.concatenate([r[k] for r in runs for k in ("first_iterations", "ours_iterations")])
    cell["scp_iterations_max"] = int(iterations.max())
    cell["scp_iterations_mean"] = float(iterations.mean())
    counts = [r[k] for r in runs for k in ("first_unconverged", "ours_unconverged")]
    cell["unconverged_steps"] = None if None in counts else sum(counts)
    cell["stuck"] = [name for r in runs for name in r["stuck"]]
    cell["build_ms_max"] = 1e3 * max(r["build_seconds"] for r in runs)
    cell["differences"] = [d for r in runs for d in r["differences"]]
    return cell


def _variant(text: str) -> tuple[str, dict]:
    """LABEL:KEY=VALUE,KEY=VALUE -> (LABEL, {KEY: VALUE}); values are Python literals."""
    label, _, settings = text.partition(":")
    if not label or not settings:
        raise argparse.ArgumentTypeError(f"expected LABEL:KEY=VALUE[,KEY=VALUE], got {text!r}")
    kwargs = {}
    for item in settings.split(","):
        key, _, value = item.partition("=")
        try:
            kwargs[key.strip()] = ast.literal_eval(value.strip())
        except (ValueError, SyntaxError):
            raise argparse.ArgumentTypeError(f"{item!r}: the value must be a Python literal") from None
    return label, kwargs


def _unknown_settings(variants: dict) -> str:
    """What is wrong with the variants' keyword arguments for Controller, or ''."""
    import inspect

    for label, kwargs in variants.items():
        source = kwargs.get("source")
        if source is not None and not (Path(str(source)) / "chatmpc_cli" / "__init__.py").is_file():
            return f"--compare {label}: source {source!r} holds no chatmpc_cli package"
        try:
            Controller, rest = controller_class(kwargs)
            inspect.signature(Controller).bind(None, **rest)
        except (TypeError, ImportError) as exc:
            return f"--compare {label}: {exc}"
    return ""


def _numbers(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated integers, got {text!r}") from None


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="J in 2, 5 and N = 8, one seed")
    ap.add_argument("--seeds", type=int, help="environments per cell (default 3, 1 with --quick)")
    ap.add_argument("--json", type=Path, help="write the table as JSON to this file")
    ap.add_argument("--plot", type=Path, default=Path("scale.png"), help="PNG plot (default scale.png)")
    ap.add_argument("--markdown", action="store_true", help="also print the table in Markdown")
    ap.add_argument("--clock", choices=("wall", "cpu"), default="wall",
                    help="time steps on the wall clock (default) or on the CPU time of the thread that runs them, "
                         "which other processes on a busy machine disturb less")
    ap.add_argument("--J", type=_numbers, help="obstacle counts, comma-separated (default 2,5,10,20,40)")
    ap.add_argument("--N", type=_numbers, help="horizons, comma-separated (default 8,16,32)")
    ap.add_argument("--compare", type=_variant, action="append", default=[], metavar="LABEL:KEY=VALUE,...",
                    help="also run a controller built with these keyword arguments (e.g. before:newton=False) "
                         "on the same environments, in the same run; repeatable")
    args = ap.parse_args(argv)
    try:
        import casadi  # noqa: F401
    except ImportError:
        print("the reference needs CasADi: pip install '.[bench]'", file=sys.stderr)
        return 2
    seeds = args.seeds or (1 if args.quick else 3)
    Ns = args.N or ((8,) if args.quick else GRID_N)
    Js = args.J or ((2, 5) if args.quick else GRID_J)
    grid = [(J, N) for N in Ns for J in Js]
    clock = time.thread_time if args.clock == "cpu" else None
    variants = dict(args.compare)
    problem = _unknown_settings(variants)
    if problem:
        ap.error(problem)
    run_environment(clutter(3, 8, -1), None, variants)   # untimed: the process's first calls stay out
    t0 = time.perf_counter()
    cells = [run_cell(J, N, seeds, clock, variants) for J, N in grid]
    report = {"seeds": seeds, "clock": args.clock, "cells": cells, "wall_seconds": time.perf_counter() - t0}
    if variants:
        report["variants"] = variants
    for label, sub in {"ours": report, **variant_reports(report)}.items():
        print_table(sub, label)
        if args.markdown:
            print(markdown_table(sub))
    print(f"plot: {plot(report, args.plot)}; {report['wall_seconds']:.0f} s")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(report, indent=1) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
