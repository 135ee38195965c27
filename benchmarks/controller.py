"""Benchmark ChatMPC's controller against the IPOPT reference of the exact problem.

    python benchmarks/controller.py [--env A --env B] [--theta 0.4,0.4 ...]
                                    [--rounds 5] [--json PATH]

For every environment and every theta = (gamma_vase, gamma_toy) (by default
the paper's three trials: 0.4/0.4, 0.2/0.4, 0.2/0.8) both controllers run the
same closed-loop episode, alternating which goes first, ``--rounds`` times.
Each controller is built once per environment and warmed up by one untimed
episode, outside the measured region.  Reported per (environment, theta):

* per-step solve time (median and p90 over all steps of all rounds) of each,
  and the ratio ours / reference of the medians: for ours the controller's
  own per-step wall time (``Episode.step_seconds``, every SCP iteration), for
  the reference the wall time of the IPOPT call(s) only;
* closed-loop cost sum_k x~(k+1)' Q x~(k+1) + u(k)' R u(k) of each, computed
  here from each trajectory with the same formula, and the relative
  difference (ours - reference) / reference;
* the largest distance between the two position trajectories over their
  common steps (and whether the step counts differ);
* barrier violations of each: steps where some h_j(x(k+1)) < (1 - gamma)
  h_j(x(k)) - 1e-6, checked here on each trajectory (for the reference also
  steps where IPOPT failed);
* SCP iterations per step of ours (median / max), steps, goal reached.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from importlib import metadata
from pathlib import Path

import numpy as np

_HERE = Path(__file__).resolve().parent
_ROOT = _HERE.parent
for _p in (str(_ROOT), str(_HERE)):
    if _p not in sys.path:
        sys.path.insert(0, _p)

from chatmpc_cli.environment_file import load_environment  # noqa: E402

PAPER_THETAS = ((0.4, 0.4), (0.2, 0.4), (0.2, 0.8))


def machine_info() -> dict:
    """CPU model, core count, OS and the versions of the libraries involved."""
    cpu = platform.processor() or "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    versions = {"python": platform.python_version()}
    for dist in ("numpy", "scipy", "cvxpy", "clarabel", "casadi"):
        try:
            versions[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            versions[dist] = None
    return {
        "cpu": cpu,
        "cores": os.cpu_count(),
        "platform": platform.platform(),
        "versions": versions,
    }


def parse_theta(text: str) -> tuple[float, float]:
    try:
        vase, toy = (float(t) for t in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"theta must be 'vase,toy' such as 0.2,0.4; got {text!r}")
    for g in (vase, toy):
        if not 0 < g <= 1:
            raise argparse.ArgumentTypeError(f"gamma must lie in (0, 1]; got {g:g}")
    return vase, toy


def gamma_of(env, theta: tuple[float, float]) -> dict[str, float]:
    """Per-type gamma: vase and toy from theta, any other type from the environment's gamma0."""
    gamma = dict(env.gamma0)
    gamma.update({"vase": theta[0], "toy": theta[1]})
    return {t: float(gamma.get(t, 0.4)) for t in env.types}


def trajectory_metrics(env, states, inputs, gamma_vec, failed=None) -> dict:
    from reference_casadi import barrier_violations, closed_loop_cost, min_clearance

    xg = np.array([env.goal[0], env.goal[1], 0.0, 0.0])
    states = np.asarray(states, dtype=float)
    inputs = np.asarray(inputs, dtype=float).reshape(-1, 2)
    return {
        "steps": int(len(inputs)),
        "reached_goal": bool(np.linalg.norm(states[-1] - xg) < env.controller.goal_tolerance),
        "cost": closed_loop_cost(env, states, inputs),
        "min_clearance": min_clearance(env, states),
        "barrier_violations": barrier_violations(env, states, gamma_vec, failed),
    }


def timing(seconds: list[np.ndarray]) -> dict:
    s = np.concatenate([np.asarray(x, dtype=float).reshape(-1) for x in seconds]) if seconds else np.zeros(0)
    if s.size == 0:
        return {"median_ms": None, "p90_ms": None, "samples": 0}
    return {
        "median_ms": float(np.median(s) * 1e3),
        "p90_ms": float(np.percentile(s, 90) * 1e3),
        "samples": int(s.size),
    }


class OursRunner:
    """ChatMPC's own controller through its episode API."""

    def __init__(self, env, clock=None):
        from chatmpc_cli.controller import Controller
        from chatmpc_cli.episode import run_episode
        from scale import _timed

        self._run = run_episode
        self.env = env
        self.controller = Controller(env)
        self.clock = clock
        if clock is not None:
            _timed(self.controller, clock)

    def run(self, gamma: dict) -> dict:
        self.controller.reset()
        if self.clock is not None:
            self.controller.clock_seconds.clear()
        ep = self._run(self.env, gamma, controller=self.controller)
        seconds = self.controller.clock_seconds if self.clock is not None else ep.step_seconds
        return {
            "states": np.asarray(ep.states, dtype=float),
            "inputs": np.asarray(ep.inputs, dtype=float).reshape(-1, 2),
            "step_seconds": np.asarray(seconds, dtype=float),
            "iterations": np.asarray(getattr(ep, "iterations", []), dtype=float),
            "reported_softened_steps": ep.softened_steps,
            "reported_goal": bool(ep.reached_goal),
        }


class ReferenceRunner:
    """The IPOPT reference of the exact nonconvex problem."""

    def __init__(self, env, clock=None):
        from reference_casadi import ReferenceController

        self.env = env
        self.controller = ReferenceController(env)
        if clock is not None:
            self.controller.clock = clock

    def run(self, gamma: dict) -> dict:
        from reference_casadi import run_reference_episode

        self.controller.reset()
        r = run_reference_episode(self.env, gamma, controller=self.controller)
        r["failed"] = r.pop("failed_steps")
        return r


def benchmark_environment(name: str, thetas, rounds: int, reference_only: bool = False, clock=None) -> list[dict]:
    env = load_environment(name)
    runners = {"reference": ReferenceRunner(env, clock)}
    if not reference_only:
        runners["ours"] = OursRunner(env, clock)
    # One untimed episode each, so that one-off costs (compilation, caches) stay out.
    for runner in runners.values():
        runner.run(gamma_of(env, thetas[0]))

    rows = []
    results = {theta: {k: [] for k in runners} for theta in thetas}
    order = list(runners)
    for r in range(rounds):
        for theta in thetas:
            gamma = gamma_of(env, theta)
            for key in order if r % 2 == 0 else order[::-1]:
                t0 = time.perf_counter()
                run = runners[key].run(gamma)
                run["episode_seconds"] = time.perf_counter() - t0   # the whole closed loop
                results[theta][key].append(run)

    for theta in thetas:
        gamma = gamma_of(env, theta)
        gamma_vec = env.gamma_vector(gamma)
        row = {"env": name, "theta": {"vase": theta[0], "toy": theta[1]}, "rounds": rounds}
        for key, runs in results[theta].items():
            first = runs[0]
            m = trajectory_metrics(env, first["states"], first["inputs"], gamma_vec, first.get("failed"))
            m["timing"] = timing([run["step_seconds"] for run in runs])
            m["episode_ms_median"] = float(np.median([run["episode_seconds"] for run in runs]) * 1e3)
            m["repeatable"] = all(
                len(run["states"]) == len(first["states"]) and np.allclose(run["states"], first["states"], atol=1e-9)
                for run in runs
            )
            if key == "ours":
                it = np.concatenate([run["iterations"] for run in runs])
                m["iterations_median"] = float(np.median(it)) if it.size else None
                m["iterations_max"] = int(np.max(it)) if it.size else None
                m["reported_softened_steps"] = first["reported_softened_steps"]
                m["reported_goal"] = first["reported_goal"]
            else:
                m["solver_failures"] = int(first["solver_failures"])
                m["penalty_steps"] = int(first["penalty_steps"])
                m["ipopt_iterations_median"] = float(np.median(first["solver_iterations"]))
            row[key] = m
        if "ours" in row:
            a, b = results[theta]["ours"][0], results[theta]["reference"][0]
            common = min(len(a["states"]), len(b["states"]))
            gap = np.linalg.norm(a["states"][:common, :2] - b["states"][:common, :2], axis=1)
            ours, ref = row["ours"], row["reference"]
            row["comparison"] = {
                "time_ratio": (
                    ours["timing"]["median_ms"] / ref["timing"]["median_ms"]
                    if ours["timing"]["median_ms"] and ref["timing"]["median_ms"]
                    else None
                ),
                "cost_relative_difference": (ours["cost"] - ref["cost"]) / ref["cost"],
                "max_position_distance": float(np.max(gap)),
                "common_steps": common - 1,
                "same_steps": ours["steps"] == ref["steps"],
            }
        rows.append(row)
    return rows


def _fmt(value, spec: str, missing: str = "-") -> str:
    return missing if value is None else format(value, spec)


def print_report(report: dict) -> None:
    from rich.console import Console
    from rich.table import Table

    # Redirected output is not cut to 80 columns: the table is wide.
    console = Console() if sys.stdout.isatty() else Console(width=180)
    m = report["machine"]
    v = m["versions"]
    console.print(f"[bold]Machine[/bold]: {m['cpu']}, {m['cores']} cores, {m['platform']}")
    console.print(
        "[bold]Libraries[/bold]: "
        + ", ".join(f"{k} {val}" for k, val in v.items() if val is not None)
    )
    console.print(f"[bold]Rounds[/bold]: {report['rounds']} (alternating which controller runs first)")
    has_ours = any("ours" in row for row in report["rows"])
    table = Table(title="ChatMPC controller vs IPOPT reference of the exact MPC-CBF problem", show_lines=False)
    cols = ["env", "θ vase/toy"]
    if has_ours:
        cols += ["ours ms med/p90", "ref ms med/p90", "time ratio", "episode ms ours/ref", "cost ours", "cost ref", "cost Δ",
                 "max pos gap", "viol ours/ref", "SCP it med/max", "steps ours/ref", "goal ours/ref"]
    else:
        cols += ["ref ms med/p90", "cost ref", "viol ref", "steps ref", "goal ref"]
    for c in cols:
        table.add_column(c, justify="right")
    for row in report["rows"]:
        ref = row["reference"]
        cells = [row["env"], f"{row['theta']['vase']:g}/{row['theta']['toy']:g}"]
        rt = ref["timing"]
        ref_t = f"{_fmt(rt['median_ms'], '.2f')}/{_fmt(rt['p90_ms'], '.2f')}"
        if has_ours and "ours" in row:
            ours, cmp_ = row["ours"], row["comparison"]
            ot = ours["timing"]
            steps = f"{ours['steps']}/{ref['steps']}"
            if not cmp_["same_steps"]:
                steps += " (differ)"
            cells += [
                f"{_fmt(ot['median_ms'], '.2f')}/{_fmt(ot['p90_ms'], '.2f')}",
                ref_t,
                f"{_fmt(cmp_['time_ratio'], '.2f')}×",
                f"{ours['episode_ms_median']:.1f}/{ref['episode_ms_median']:.1f}",
                f"{ours['cost']:.3f}",
                f"{ref['cost']:.3f}",
                f"{cmp_['cost_relative_difference']:+.1e}",
                f"{cmp_['max_position_distance']:.2e}",
                f"{ours['barrier_violations']}/{ref['barrier_violations']}",
                f"{_fmt(ours['iterations_median'], 'g')}/{_fmt(ours['iterations_max'], 'd')}",
                steps,
                f"{'yes' if ours['reached_goal'] else 'no'}/{'yes' if ref['reached_goal'] else 'no'}",
            ]
        else:
            cells += [ref_t, f"{ref['cost']:.3f}", str(ref["barrier_violations"]), str(ref["steps"]),
                      "yes" if ref["reached_goal"] else "no"]
        table.add_row(*cells)
    console.print(table)
    console.print(
        "time: wall time per closed-loop step (ours: the controller's step, all SCP iterations; "
        "reference: the IPOPT call(s)), median/p90 over all steps of all rounds; "
        "time ratio = ours/reference (medians); episode ms = wall time of a whole closed-loop run, median over "
        "rounds; cost Δ = (ours − ref)/ref; "
        "max pos gap = largest distance between the two position trajectories over their common steps."
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--env", action="append", help="environment name or file (repeatable; default A and B)")
    ap.add_argument("--theta", action="append", type=parse_theta,
                    help="gamma_vase,gamma_toy (repeatable; default the paper's 0.4,0.4 0.2,0.4 0.2,0.8)")
    ap.add_argument("--rounds", type=int, default=5, help="episodes per controller and theta (default 5)")
    ap.add_argument("--json", type=Path, help="also write the table as JSON to this file")
    ap.add_argument("--reference-only", action="store_true", help="run only the IPOPT reference")
    ap.add_argument("--clock", choices=("wall", "cpu"), default="wall",
                    help="time steps on the wall clock (default) or on the CPU time of the thread that runs them")
    args = ap.parse_args(argv)
    if args.rounds < 1:
        ap.error("--rounds must be at least 1")
    try:
        import casadi  # noqa: F401
    except ImportError:
        print("the reference needs CasADi: pip install '.[bench]'", file=sys.stderr)
        return 2
    envs = args.env or ["A", "B"]
    thetas = tuple(args.theta or PAPER_THETAS)
    rows = []
    for name in envs:
        rows += benchmark_environment(name, thetas, args.rounds, reference_only=args.reference_only,
                                      clock=time.thread_time if args.clock == "cpu" else None)
    report = {"machine": machine_info(), "rounds": args.rounds, "clock": args.clock, "rows": rows}
    print_report(report)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(report, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
