"""Time of one chat turn: from a prompt (Enter) to the new pictures written.

    python benchmarks/chat_turn.py [--env A] [--turns 8] [--model M] [--json PATH]

The sentence model is loaded and Trial 1 is run first (not timed).  Then each
turn gives the session one prompt and runs the next trial, exactly as
``chatmpc chat`` does, and splits the wall time into

  interpret  the interpreter (sentence model, classifier, parameter update)
             and the profile write that records the new theta,
  episode    the closed-loop run from start to goal with the new theta,
  pictures   the map (all trials so far overlaid) and the clearance plot,
  total      the whole turn, including the final profile write.

The prompts alternate between keeping away and coming closer so that theta
changes on every turn.  Reported: median, minimum and maximum of each part.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

_ROOT = Path(__file__).resolve().parents[1]
if str(_ROOT) not in sys.path:
    sys.path.insert(0, str(_ROOT))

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
PARTS = ("interpret", "episode", "pictures", "total")


def measure(env_name: str, turns: int, model: str | None, out: Path, parallel: bool = True) -> dict:
    from chatmpc_cli.environment import load_environment
    from chatmpc_cli.session import Session

    env = load_environment(env_name)
    session = Session(env, out=out, profile=out / "profile.json", model=model, parallel_pictures=parallel)
    t0 = time.perf_counter()
    session.load_model()
    load_seconds = time.perf_counter() - t0
    t0 = time.perf_counter()
    session.run_trial()
    first_trial = time.perf_counter() - t0

    rows = []
    for k in range(turns):
        prompt = PROMPTS[k % len(PROMPTS)]
        t0 = time.perf_counter()
        change = session.prompt(prompt)
        t1 = time.perf_counter()
        trial = session.run_trial()
        t2 = time.perf_counter()
        rows.append({
            "prompt": prompt,
            "trial": trial.number,
            "changed": change.changed,
            "gamma": dict(trial.gamma),
            "interpret": t1 - t0,
            "episode": trial.seconds["episode"],
            "pictures": trial.seconds["pictures"],
            "total": t2 - t0,
        })
    session.close()
    summary = {
        part: {
            "median": statistics.median(r[part] for r in rows),
            "min": min(r[part] for r in rows),
            "max": max(r[part] for r in rows),
        }
        for part in PARTS
    }
    return {
        "environment": env.name,
        "turns": turns,
        "parallel_pictures": parallel,
        "model_load_seconds": load_seconds,
        "first_trial_seconds": first_trial,
        "summary": summary,
        "rows": rows,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--env", default="A", help="environment: A, B or a YAML path (default A)")
    parser.add_argument("--turns", type=int, default=8, help="number of prompts to time (default 8)")
    parser.add_argument("--model", default=None, help="sentence model folder or cached name")
    parser.add_argument("--serial", action="store_true",
                        help="draw both pictures in this process, one after the other (as without a spare core)")
    parser.add_argument("--json", type=Path, default=None, help="also write the results here")
    args = parser.parse_args(argv)
    if args.turns < 1:
        parser.error("--turns must be at least 1")
    with tempfile.TemporaryDirectory(prefix="chatmpc-turn-") as tmp:
        result = measure(args.env, args.turns, args.model, Path(tmp), parallel=not args.serial)
    s = result["summary"]
    how = "map and clearance drawn in parallel" if result["parallel_pictures"] else "pictures drawn one after the other"
    print(f"chat turn in environment {result['environment']}, {result['turns']} prompts, {how} "
          f"(model loaded in {result['model_load_seconds']:.1f} s, not counted)")
    print(f"{'part':10s} {'median':>9s} {'min':>9s} {'max':>9s}")
    for part in PARTS:
        print(f"{part:10s} {1e3 * s[part]['median']:7.0f}ms {1e3 * s[part]['min']:7.0f}ms {1e3 * s[part]['max']:7.0f}ms")
    if args.json is not None:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")
        print(f"results: {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
