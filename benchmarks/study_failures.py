"""Why the users a study left unsatisfied are unsatisfied: one cause per user, counted.

    python benchmarks/study_failures.py RECORD.json [--update adaptive] [--first N] [--limit N]
                                        [--users-out PATH]

RECORD is a ``chatmpc study --json`` record made with ``--oracle`` (the updater alone).
Each unsatisfied user of the updater is re-run in this process (the same user, the
same sentence stream) and given the first cause that fits, in this order:

  slips            satisfied within the budget when it makes no slips and no off-topic sentences
  budget           satisfied when the budget is 3 times as large (the updater is slow, not stuck)
  at bound         the user gave up, every type it would ask about being at its bound, or (users
                   that repeat themselves) its last two prompts asked for a gamma at its bound
  goal             every band met at the end but the robot fell short of the goal
  one type         the type complained about last reaches a state that satisfies the user by its
                   own gamma alone (a sweep of 25 values, the others where the updater left them):
                   the updater's grid or order missed it
  coupling         that type's gamma can put it in its band, but only by moving another type out
  route flip       that type's clearance jumps over its band (values below and above, none inside)
  out of range     that type's band is beyond what its gamma in [gamma_min, 1] can give
                   (the last three: only a coordinated move of several gammas, as theta* has, does)

--first N looks only at users 0 .. N-1 (user i is the same user in every study of the same
seed and environments, so a larger study's first N compare with a smaller one).  Prints the table; nothing is written unless --users-out is given (one line per user and cause).
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import sys
from dataclasses import replace
from pathlib import Path

_ROOT = Path(__file__).resolve().parents[1]
if str(_ROOT) not in sys.path:
    sys.path.insert(0, str(_ROOT))

CAUSES = ("slips", "budget", "at bound", "goal", "one type", "coupling", "route flip", "out of range")


def classify(record: dict, updater: str, limit: int | None = None,
             first: int | None = None) -> list[tuple[int, str]]:
    import numpy as np

    from chatmpc_cli.environment_file import load_environment
    from chatmpc_cli.parts import Parts
    from chatmpc_cli.study import TALK_KEY, Episodes, StudySettings, run_loop, seeds, updater_key
    from chatmpc_cli.study_envs import study_environments
    from chatmpc_cli.theta import GAMMA_MAX, GAMMA_MIN
    from chatmpc_cli.users import Behaviour, SimulatedUser

    s = record["settings"]
    behaviour = Behaviour(**{k: tuple(v) if isinstance(v, list) else v for k, v in s["behaviour"].items()})
    settings = StudySettings(environments=tuple(s["environments"]), random=s["random"], users=s["users"],
                             budget=s["budget"], seed=s["seed"], oracle=True, behaviour=behaviour)
    parts = Parts()
    envs = {e.name: e for e in study_environments([load_environment(n) for n in s["environments"]], s["random"],
                                                   s["seed"], Episodes(parts))}
    grid = [float(g) for g in np.exp(np.linspace(math.log(GAMMA_MIN), math.log(GAMMA_MAX), 25))]
    out = []
    left = [u for u in record["users"] if not u["results"][updater]["satisfied"]
            and (first is None or u["index"] < first)][:limit]
    for u in left:
        env = envs[u["environment"]]
        episodes = Episodes(parts)
        user = SimulatedUser(u["index"], env.name, u["theta_star"],
                             {t: tuple(b) if b else None for t, b in u["bands"].items()}, behaviour=behaviour)

        def again(**change):
            rng = seeds(s["seed"], TALK_KEY, u["index"], updater_key(updater))
            b = replace(behaviour, **change.pop("talk", {}))
            return run_loop(replace(user, behaviour=b), env, updater, replace(settings, **change), parts, episodes,
                            rng)["satisfied"]

        result = u["results"][updater]
        out.append((u["index"], _cause(user, env, result, episodes, grid, again, GAMMA_MIN, GAMMA_MAX)))
    return out


def _cause(user, env, result, episodes, grid, again, gmin, gmax) -> str:
    trials = result["trials"]
    if again(talk={"off_topic_rate": 0.0, "wrong_rate": 0.0}):
        return "slips"
    if again(budget=3 * (len(trials) - 1)):
        return "budget"
    if result.get("gave_up"):
        return "at bound"
    asked = [(t["meant"], t["gamma"]) for t in trials[-2:] if t["meant"]]
    if len(asked) == 2 and all(any((s < 0 and g[k] <= gmin) or (s > 0 and g[k] >= gmax)
                                   for k, s in m.items() if s) for m, g in asked):
        return "at bound"
    last = trials[-1]
    wish = user.wish(last["clearance"], last["reached_goal"])
    if not user.misses(last["clearance"]):
        return "goal"
    t = next(iter(wish))
    band = user.bands[t]
    seen = []
    for g in grid:
        e = episodes.run(env, {**last["gamma"], t: g})
        c = e.min_clearance_by_type()
        if user.satisfied(c, e.reached_goal):
            return "one type"
        seen.append(c[t])
    if any(band[0] <= c <= band[1] for c in seen):
        return "coupling"
    if min(seen) < band[0] and max(seen) > band[1]:
        return "route flip"
    return "out of range"


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("record", type=Path)
    p.add_argument("--update", default="adaptive")
    p.add_argument("--limit", type=int, default=None)
    p.add_argument("--first", type=int, default=None)
    p.add_argument("--users-out", type=Path, default=None)
    a = p.parse_args()
    record = json.loads(a.record.read_text())
    if not record["settings"]["oracle"]:
        sys.exit(f"{a.record}: not an --oracle study; the causes are the updater's alone only with the oracle")
    causes = classify(record, a.update, a.limit, a.first)
    counts = collections.Counter(c for _, c in causes)
    n = sum(a.first is None or u["index"] < a.first for u in record["users"])
    print(f"{a.update}: {len(causes)} of {n} users unsatisfied ({a.record})")
    print("| cause | users |")
    print("|---|---|")
    for c in CAUSES:
        print(f"| {c} | {counts.get(c, 0)} |")
    if a.users_out:
        a.users_out.write_text("".join(f"{i}\t{c}\n" for i, c in causes))


if __name__ == "__main__":
    main()
