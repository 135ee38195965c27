"""The personalization loop studied: simulated users, the paper's updater against the adaptive one.

    python benchmarks/study.py [--users 1000] [--random 200] [--big 10000] [--throughput 150]
                               [--workers 2] [--out DIR] [--json PATH] [--docs] [--quick]

Runs ``chatmpc study`` as separate processes (each on a local Dask cluster):

  real        --users over A, B and --random environments, paper and adaptive, the real interpreter
  oracle      the same users with the true markers (the updaters alone)
  paper       --paper-users in A and B alone, the real interpreter
  throughput  --throughput users with the real interpreter on 1 and on 2 workers: episodes per
              second, overall and after the first user (cluster start and model loading excluded)
  big         --big users, adaptive only, with the oracle: does a run of that size complete, and how long

and prints, per run, the satisfied fraction, median prompts, barrier violations and interpreter
errors, what the users left unsatisfied had last seen, and for every updater's unsatisfied users
with the oracle the cause (study_failures.py: slips, budget, at bound, goal, one type, coupling,
route flip, out of range).  --docs copies the curve and the
theta paths to docs/ and draws the toy example.  --quick: a few users, the oracle only (a smoke run).
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

_ROOT = Path(__file__).resolve().parents[1]
if str(_ROOT) not in sys.path:
    sys.path.insert(0, str(_ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))

from study_failures import CAUSES, classify  # noqa: E402


def study(out: Path, *args: str, timeout: float = 7200) -> tuple[dict, dict, float]:
    """Run one study; its --json record, its runs.jsonl entry and the wall time of the process."""
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in (str(_ROOT), os.environ.get("PYTHONPATH"))
                                                          if p), "MPLBACKEND": "Agg"}
    if out.exists():
        shutil.rmtree(out)
    record = out.with_suffix(".json")
    t0 = time.perf_counter()
    result = subprocess.run([sys.executable, "-m", "chatmpc_cli", "study", *args, "--out", str(out),
                             "--json", str(record)], capture_output=True, text=True, env=env, timeout=timeout)
    wall = time.perf_counter() - t0
    if result.returncode != 0:
        sys.exit(f"chatmpc study {' '.join(args)} failed ({result.returncode}):\n{result.stderr[-2000:]}")
    runs = [json.loads(line) for line in (out / "runs.jsonl").read_text().splitlines()]
    return json.loads(record.read_text()), runs[-1], wall


def rows(record: dict, where: str = "all") -> dict:
    return {r["update"]: r for r in record["summary"] if r["environment"] == where}


def grouped(record: dict, updater: str) -> dict[str, tuple[int, int, float | None]]:
    """satisfied, users, median prompts for A, B and the random environments together."""
    out = {}
    named = record["settings"]["environments"]
    groups = [(n, {n}) for n in named] + [("random", None)]
    for name, members in groups:
        mine = [u["results"][updater] for u in record["users"]
                if (u["environment"] in members if members else u["environment"] not in named)]
        done = sorted(r["prompts"] for r in mine if r["satisfied"])
        median = None if not done else (done[len(done) // 2] if len(done) % 2 else
                                        (done[len(done) // 2 - 1] + done[len(done) // 2]) / 2)
        out[name] = (len(done), len(mine), median)
    return out


def why_unsatisfied(record: dict, updater: str) -> collections.Counter:
    counts = collections.Counter()
    for u in record["users"]:
        r = u["results"][updater]
        if r["satisfied"]:
            continue
        last = r["trials"][-1]
        labels = set(last["outcome"].values())
        misread = last["meant"] is not None and last["read"] != last["meant"]
        label = next((x for x in ("at bound", "opposite", "no change", "as asked") if x in labels), None)
        counts["misread" if misread and label is None else label or "nothing asked"] += 1
        reach = _revisits(r["trials"])
        counts["cycling (a clearance seen before)"] += reach
    return counts


def _revisits(trials) -> int:
    seen = [json.dumps(t["clearance"], sort_keys=True) for t in trials]
    return int(len(seen) >= 4 and seen[-1] in seen[:-1])


def compare_readers(real: dict, oracle: dict) -> dict[str, tuple[int, int]]:
    """Per updater: users satisfied with the oracle but not the interpreter, and the other way
    (the same seed gives the same users, theta* and bands, in both)."""
    out = {}
    for n in rows(real):
        pairs = list(zip(real["users"], oracle["users"]))
        assert all(a["index"] == b["index"] and a["bands"] == b["bands"] for a, b in pairs)
        only_oracle = sum(b["results"][n]["satisfied"] and not a["results"][n]["satisfied"] for a, b in pairs)
        only_real = sum(a["results"][n]["satisfied"] and not b["results"][n]["satisfied"] for a, b in pairs)
        out[n] = (only_oracle, only_real)
    return out


def throughput(run: dict) -> tuple[float, float | None]:
    overall = run["episodes"] / run["seconds"]
    rest = run["seconds"] - (run["first_user_seconds"] or 0)
    steady = (run["episodes"] - run["first_user_episodes"]) / rest if rest > 0 and run["users"] > 1 else None
    return overall, steady


def print_run(name: str, record: dict, run: dict, wall: float) -> None:
    print(f"\n## {name}: {record['settings']['users']} users, {_where(record)}, "
          f"{'oracle' if record['settings']['oracle'] else 'real interpreter'}; "
          f"{run['episodes']} episodes in {run['seconds']:.0f} s on {run['workers']} workers "
          f"(process {wall:.0f} s)")
    print("| updater | satisfied | median prompts | satisfied at Trial 1 | barrier violations | "
          "softened steps | gave up | interpreter errors | reversed | asked |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for n, r in rows(record).items():
        start = sum(u["results"][n]["satisfied"] and u["results"][n]["prompts"] == 0 for u in record["users"])
        print(f"| {n} | {r['satisfied']}/{r['users']} ({100 * r['satisfied_fraction']:.1f} %) | "
              f"{r['median_prompts']} | {start} | {r['barrier_violations']} | {r.get('softened_steps', 0)} | "
              f"{sum(u['results'][n].get('gave_up', False) for u in record['users'])} | "
              f"{r['interpreter_errors']} of {r['prompts']} prompts | {r['reversals']} | {r.get('questions', 0)} |")
    print("\n| updater | " + " | ".join(grouped(record, next(iter(rows(record)))).keys()) + " |")
    print("|---|" + "---|" * len(grouped(record, next(iter(rows(record))))))
    for n in rows(record):
        cells = [f"{k}/{m} ({100 * k / m:.0f} %), median {med}" if m else "—"
                 for k, m, med in grouped(record, n).values()]
        print(f"| {n} | " + " | ".join(cells) + " |")
    for n in rows(record):
        why = why_unsatisfied(record, n)
        print(f"{n}: unsatisfied users by their last prompt's outcome: " +
              ", ".join(f"{k} {v}" for k, v in why.most_common()))


def _where(record: dict) -> str:
    s = record["settings"]
    return ", ".join(s["environments"] + ([f"{s['random']} random"] if s["random"] else []))


def draw_toy(path: Path) -> None:
    """Environment A, gamma_vase = 0.2, a user who wants the toy at 0.65-0.75 m: the
    staircase of toy clearance against gamma_toy and the two updaters' paths on it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from chatmpc_cli.environment_file import load_environment
    from chatmpc_cli.parts import Parts
    from chatmpc_cli.study import Episodes, StudySettings, run_loop
    from chatmpc_cli.users import Behaviour, SimulatedUser

    env = load_environment("A")
    parts = Parts()
    episodes = Episodes(parts)
    grid = np.exp(np.linspace(math.log(0.05), 0.0, 60))
    stair = [episodes.run(env, {"vase": 0.2, "toy": float(g)}).min_clearance_by_type()["toy"] for g in grid]
    user = SimulatedUser(0, "A", {"vase": 0.2, "toy": 0.28}, {"vase": None, "toy": (0.65, 0.75)},
                         behaviour=Behaviour(pair_rate=0, typo_rate=0, off_topic_rate=0, wrong_rate=0))
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2), dpi=120, gridspec_kw={"width_ratios": [1.2, 1]})
    ax.plot(grid, stair, color="0.55", lw=1.8, label="toy clearance at γ_toy (γ_vase = 0.2)")
    for a in (ax, bx):
        a.axhspan(0.65, 0.75, color="#2ca02c", alpha=0.15, label="the user's band, 0.65–0.75 m")
    for k, (name, colour) in enumerate((("paper", "#d62728"), ("adaptive", "#1f77b4"))):
        result = run_loop(user, env, name, StudySettings(budget=6, oracle=True), parts, episodes,
                          np.random.default_rng(0), theta={"vase": 0.2, "toy": 0.4})
        xs = [t["gamma"]["toy"] for t in result["trials"]]
        ys = [t["clearance"]["toy"] for t in result["trials"]]
        ax.plot(xs, ys, "o", color=colour, ms=9 - 4 * k, mfc="white" if k == 0 else colour, zorder=3,
                label=f"{name}: γ_toy " + " → ".join(f"{x:.2g}" for x in xs[:5]) + (" …" if len(xs) > 5 else ""))
        done = "satisfied" if result["satisfied"] else "not satisfied"
        bx.plot(range(1, len(ys) + 1), ys, "-o", color=colour, ms=7 - 2 * k, mfc="white" if k == 0 else colour,
                label=f"{name}: {done} after {len(ys) - 1} prompts")
    ax.set_xscale("log")
    ax.set_xlabel("γ_toy")
    ax.set_ylabel("min clearance toy [m]")
    ax.set_title("Environment A: clearance against γ_toy", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    bx.set_xlabel("trial")
    bx.set_ylabel("min clearance toy [m]")
    bx.set_title("the paper's rule goes back and forth; adaptive bisects", fontsize=10)
    bx.grid(alpha=0.3)
    bx.set_ylim(0.5, 1.1)
    bx.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, bbox_inches="tight")
    plt.close(fig)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--users", type=int, default=1000)
    p.add_argument("--random", type=int, default=200)
    p.add_argument("--big", type=int, default=10000, help="0: skip the large run")
    p.add_argument("--throughput", type=int, default=150)
    p.add_argument("--paper-users", type=int, default=200, help="users in A and B alone (half each)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", type=Path, default=None)
    p.add_argument("--json", type=Path, default=None)
    p.add_argument("--docs", action="store_true")
    p.add_argument("--quick", action="store_true")
    a = p.parse_args()
    if a.quick:
        a.users, a.random, a.big, a.throughput, a.paper_users = 6, 1, 12, 4, 4
    out = a.out or Path(tempfile.mkdtemp(prefix="chatmpc-study-"))
    out.mkdir(parents=True, exist_ok=True)
    base = ["--env", "A", "--env", "B", "--random", str(a.random), "--budget", "8", "--seed", "0"]
    both = ["--update", "paper", "--update", "adaptive"]
    real_flag = ["--oracle"] if a.quick else []
    started = time.perf_counter()
    results = {}
    for name, extra in (("real", real_flag), ("oracle", ["--oracle"])):
        record, run, wall = study(out / name, *base, "--users", str(a.users), *both, *extra,
                                  "--workers", str(a.workers))
        print_run(name, record, run, wall)
        results[name] = {"summary": record["summary"], "run": run, "wall": wall}
    record, run, wall = study(out / "paper-environments", "--env", "A", "--env", "B", "--budget", "8", "--seed", "0",
                              "--users", str(a.paper_users), *both, *real_flag, "--workers", str(a.workers))
    print_run("the paper's environments", record, run, wall)
    results["paper-environments"] = {"summary": record["summary"], "run": run, "wall": wall}
    print("\n## Throughput (episodes per second)")
    print("| workers | users | episodes | seconds | overall | after the first user |")
    print("|---|---|---|---|---|---|")
    results["throughput"] = []
    for w in (1, 2):
        record, run, wall = study(out / f"throughput-{w}", *base, "--users", str(a.throughput), *both, *real_flag,
                                  "--workers", str(w))
        overall, steady = throughput(run)
        print(f"| {w} | {run['users']} | {run['episodes']} | {run['seconds']:.1f} | {overall:.1f} | "
              f"{'—' if steady is None else f'{steady:.1f}'} |")
        results["throughput"].append({"workers": w, **run, "overall": overall, "steady": steady})
    if a.big:
        record, run, wall = study(out / "big", *base, "--users", str(a.big), "--update", "adaptive", "--oracle",
                                  "--workers", str(a.workers))
        r = rows(record)["adaptive"]
        print(f"\n## {a.big} users (adaptive, oracle, {a.workers} workers): completed in {run['seconds']:.0f} s "
              f"(process {wall:.0f} s), {run['episodes']} episodes, satisfied {100 * r['satisfied_fraction']:.1f} %, "
              f"median {r['median_prompts']}, violations {r['barrier_violations']}, softened steps {r.get('softened_steps', 0)}")
        results["big"] = {"summary": record["summary"], "run": run, "wall": wall}
    oracle_record = json.loads((out / "oracle.json").read_text())
    real_record = json.loads((out / "real.json").read_text())
    paired = compare_readers(real_record, oracle_record)
    print("\nthe same users, real interpreter against oracle: " +
          "; ".join(f"{n}: {a} satisfied only with the oracle, {b} only with the interpreter"
                    for n, (a, b) in paired.items()))
    results["paired"] = paired
    results["failures"] = {}
    for n in rows(oracle_record):
        causes = collections.Counter(c for _, c in classify(oracle_record, n, limit=3 if a.quick else None))
        print(f"\n{n}, oracle, why the unsatisfied users are unsatisfied (benchmarks/study_failures.py): " +
              ", ".join(f"{c} {causes.get(c, 0)}" for c in CAUSES))
        results["failures"][n] = dict(causes)
    print(f"\nbenchmark wall time {time.perf_counter() - started:.0f} s; studies in {out}")
    if a.docs:
        docs = _ROOT / "docs"
        shutil.copy(out / "real" / "curve.png", docs / "study-curve.png")
        shutil.copy(out / "real" / "paths.png", docs / "study-paths.png")
        draw_toy(docs / "study-toy.png")
        print("pictures: docs/study-curve.png, docs/study-paths.png, docs/study-toy.png")
    if a.json is not None:
        a.json.write_text(json.dumps(results, indent=1) + "\n")


if __name__ == "__main__":
    main()
