"""Studies of the personalization loop: simulated users through the loop, per updater.

A study has settings (:class:`StudySettings`): environments (named files and
seeded random ones, ``study_envs.py``), a number of users, the
updaters to compare, a budget of prompts and a seed.  User ``i`` lives in
environment ``i mod E`` (users are spread over the environments, a few per
environment; see docs/study.md for why not every user in every environment).
For each updater the same user (the same hidden theta*, bands and way of
talking) goes through the loop of ``Session``: Trial 1 at gamma0, then, while
unsatisfied and within budget, one sentence, the interpreter (or the oracle,
which gives the sentence's true marker), the updater, and the next trial.

:func:`run_user` is one user, a pure function of the settings, the user's
index and its environment: seeds come from ``SeedSequence(seed, spawn_key)``
with the user's index, so the same seed gives the same study however many
workers run it (``study_dask.py``).  :func:`summarize` turns user records
into the summary rows; ``study_report.py`` writes the report, ``study_plots.py`` the plots.
Nothing here prints.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, field
from typing import Mapping, Sequence

import numpy as np

from .environment import Environment
from .users import Behaviour, SimulatedUser, draw_user, load_phrase_bank

ENV_KEY, USER_KEY, TALK_KEY = 1, 2, 3


@dataclass(frozen=True)
class StudySettings:
    environments: tuple[str, ...] = ("A",)      # names or files given with --env, in order
    random: int = 0                             # seeded random environments after them
    users: int = 10
    updaters: tuple[str, ...] = ("paper", "adaptive")
    budget: int = 8                             # prompts a user types at most
    seed: int = 0
    oracle: bool = False                        # the sentence's true marker instead of the interpreter
    update_constant: float | None = None        # one d for every type instead of the environment's
    model: str | None = None
    behaviour: Behaviour = field(default_factory=Behaviour)

    def to_dict(self) -> dict:
        out = {k: getattr(self, k) for k in ("random", "users", "budget", "seed", "oracle", "update_constant",
                                              "model")}
        return {"environments": list(self.environments), "updaters": list(self.updaters), **out,
                "behaviour": self.behaviour.to_dict()}


def seeds(seed: int, *key: int) -> np.random.Generator:
    """The generator for one part of a study: ``SeedSequence(seed, spawn_key=key)``."""
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=tuple(int(k) for k in key)))


def updater_key(name: str) -> int:
    """A stable number for an updater, so that its draws do not depend on which others run."""
    return zlib.crc32(name.encode())


# ----------------------------------------------------------------------------- one user

class Episodes:
    """Episodes by (environment, gamma), run on the parts' controllers with fresh solvers
    (so each is bitwise the same whatever ran before), remembered within one user."""

    def __init__(self, parts):
        self.parts = parts
        self.memo: dict = {}
        self.run_count = 0

    def run(self, env: Environment, gamma: Mapping[str, float]):
        from .episode import run_episode

        key = (env.source, env.name, tuple(sorted((t, float(g)) for t, g in gamma.items())))
        if key not in self.memo:
            controller = self.parts.controller(env)
            controller.reset(solvers=True)
            self.memo[key] = run_episode(env, gamma, controller=controller)
            self.run_count += 1
        return self.memo[key]

    def probe(self, env: Environment):
        def run(gamma):
            e = self.run(env, gamma)
            return e.min_clearance_by_type(), bool(e.reached_goal), e.softened_steps
        return run


class Oracle:
    """A stand-in for the interpreter that reads each sentence as its true marker."""

    def __init__(self, types: Sequence[str] = ()):
        self.types = tuple(types)
        self.expected: dict[str, int] = {}

    def load(self):
        return self

    def with_types(self, types):
        return self

    def extract(self, prompt: str):
        from .interpreter import Intent

        marker = {t: int(self.expected.get(t, 0)) for t in self.expected}
        return Intent(prompt, marker, "oracle: the sentence's true marker")


class OracleParts:
    """The worker's parts with the oracle in place of the interpreter."""

    def __init__(self, parts, oracle: Oracle):
        self.parts, self.oracle = parts, oracle

    def controller(self, env):
        return self.parts.controller(env)

    def interpreter(self, types, aliases=None):
        return self.oracle


def run_user(settings: StudySettings, index: int, env: Environment, parts) -> dict:
    """One simulated user through the loop with each updater: a JSON-ready record."""
    episodes = Episodes(parts)
    user = draw_user(index, env.name, env.types, env.gamma0, episodes.probe(env), seeds(settings.seed, USER_KEY, index),
                     settings.behaviour)
    record = user.to_dict()
    record["results"] = {}
    for name in settings.updaters:
        rng = seeds(settings.seed, TALK_KEY, index, updater_key(name))
        record["results"][name] = run_loop(user, env, name, settings, parts, episodes, rng)
    record["episodes"] = episodes.run_count
    return record


def run_loop(user: SimulatedUser, env: Environment, updater: str, settings: StudySettings, parts, episodes: Episodes,
             rng: np.random.Generator, theta: Mapping[str, float] | None = None, bank=None) -> dict:
    """The loop for one user and one updater: Trial 1, then sentence, update, trial, until
    satisfied or out of budget."""
    from .session import Session

    bank = bank or _bank()
    oracle = Oracle(env.types) if settings.oracle else None
    session = Session(env, parts=OracleParts(parts, oracle) if oracle else parts, theta=theta,
                      runner=lambda e, gamma, controller, label: episodes.run(e, gamma), draw=False,
                      updater=updater, update_constant=settings.update_constant)
    trials = [_trial_record(session.run_trial(), user, None, None)]
    errors = reversals = questions = 0
    at_bound: dict[str, int] = {}
    gave_up = False
    while not trials[-1]["satisfied"] and len(trials) <= settings.budget:
        last = session.current_trials[-1].episode
        at_bound = _at_bound(at_bound, trials[-1], session.gamma)
        said = user.says(last.min_clearance_by_type(), rng, bank, bool(last.reached_goal), at_bound)
        if said is None:
            gave_up = True
            break                       # every type it would ask about is at its bound: it gives up
        if oracle is not None:
            oracle.expected = dict(said.marker)
        asked: list[str] = []
        change = session.prompt(said.text, confirm=_truthful(session, said, asked))
        read = {t: int(change.marker.get(t, 0)) for t in env.types}
        errors += read != said.marker
        reversals += any(read[t] * said.marker[t] < 0 for t in env.types)
        questions += bool(asked)
        trials.append(_trial_record(session.run_trial(), user, said, read, asked[0] if asked else None))
    satisfied = trials[-1]["satisfied"]
    return {
        "satisfied": satisfied,
        "prompts": len(trials) - 1,
        "gave_up": gave_up,
        "interpreter_errors": errors,
        "reversals": reversals,
        "questions": questions,
        "barrier_violations": sum(t["violations"] for t in trials),
        "softened_steps": sum(t["softened"] for t in trials),
        "trials": trials,
    }


def _at_bound(known: Mapping[str, int], trial: dict, gamma: Mapping[str, float]) -> dict[str, int]:
    """The types the chat has said are at their bound the way the user asked (outcome
    "at bound"), kept while their gamma stays at that bound."""
    from .theta import GAMMA_MAX, GAMMA_MIN

    known = {**known, **{t: trial["read"][t] for t, label in trial["outcome"].items() if label == "at bound"}}
    return {t: s for t, s in known.items() if gamma[t] == (GAMMA_MIN if s < 0 else GAMMA_MAX)}


def _truthful(session, said, asked: list):
    """The user's answer when the interpreter asks about its reading: yes exactly when the
    reading it proposes is what the sentence meant."""
    def confirm(question: str) -> bool:
        proposed = session.interpreter().extract(said.text).marker
        yes = {t: int(proposed.get(t, 0)) for t in said.marker} == said.marker
        asked.append(f"{question} {'yes' if yes else 'no'}")
        return yes
    return confirm


def _trial_record(trial, user: SimulatedUser, said, read, asked: str | None = None) -> dict:
    e = trial.episode
    clearance = e.min_clearance_by_type()
    from .outcome import labels

    return {
        "prompt": said.text if said else None,
        "kind": said.kind if said else None,
        "meant": said.marker if said else None,
        "read": read,
        "asked": asked,
        "gamma": {t: float(g) for t, g in trial.gamma.items()},
        "clearance": {t: round(c, 6) for t, c in clearance.items()},
        "reached_goal": bool(e.reached_goal),
        "violations": e.steps_inside_margin,      # a barrier violation: inside a margin (h < 0)
        "softened": e.softened_steps,         # softened, counted apart: it may stay outside every margin
        "outcome": labels(trial.outcome),
        "satisfied": user.satisfied(clearance, bool(e.reached_goal)),
    }


_BANK = None


def _bank():
    global _BANK
    if _BANK is None:
        _BANK = load_phrase_bank()
    return _BANK


# ----------------------------------------------------------------------------- summary

def summarize(users: Sequence[dict], updaters: Sequence[str], environments: Sequence[str]) -> list[dict]:
    """One row per updater and environment ("all" first): users, satisfied, median prompts
    (of the satisfied users), barrier violations (steps inside a margin), softened steps and
    interpreter errors."""
    rows = []
    for name in updaters:
        for where in ["all", *environments]:
            mine = [u["results"][name] for u in users if where == "all" or u["environment"] == where]
            if not mine and where != "all":
                continue
            done = [r["prompts"] for r in mine if r["satisfied"]]
            rows.append({
                "update": name,
                "environment": where,
                "users": len(mine),
                "satisfied": len(done),
                "satisfied_fraction": round(len(done) / len(mine), 6) if mine else 0.0,
                "median_prompts": float(np.median(done)) if done else None,
                "satisfied_at_start": sum(p == 0 for p in done),
                "prompts": sum(r["prompts"] for r in mine),
                "barrier_violations": sum(r["barrier_violations"] for r in mine),
                "softened_steps": sum(r.get("softened_steps", 0) for r in mine),
                "interpreter_errors": sum(r["interpreter_errors"] for r in mine),
                "reversals": sum(r["reversals"] for r in mine),
                "questions": sum(r.get("questions", 0) for r in mine),
            })
    return rows


def satisfied_curve(users: Sequence[dict], updater: str, budget: int) -> list[float]:
    """Fraction of users satisfied within k prompts, k = 0 .. budget."""
    n = len(users) or 1
    prompts = [u["results"][updater]["prompts"] for u in users if u["results"][updater]["satisfied"]]
    return [sum(p <= k for p in prompts) / n for k in range(budget + 1)]
