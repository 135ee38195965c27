"""Hostile battery: environment files, generated and named, through the loader and
the real ``chatmpc run``.

Whatever a file holds, loading it gives an Environment within the limits or one
ConfigError line naming the file (and the field); ``run`` then exits 0, or 2
with one ``error:`` line, before any episode.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from chatmpc_cli import fields as F
from chatmpc_cli.environment import ConfigError
from chatmpc_cli.environment_file import load_environment
from conftest import this_checkout
from hostile import GOOD_ENV, STABLE, explain, invoke, record

GOOD = yaml.safe_load(GOOD_ENV)
FIELDS = [("name",), ("start",), ("start", 2), ("goal",), ("goal", 0), ("obstacles",), ("obstacles", 0),
          ("obstacles", 0, "type"), ("obstacles", 0, "position"), ("obstacles", 0, "position", 1),
          ("obstacles", 1, "margin"), ("controller",), ("controller", "dt"), ("controller", "horizon"),
          ("controller", "max_steps"), ("controller", "goal_tolerance"), ("controller", "u_max"),
          ("controller", "Q"), ("controller", "R"), ("personalization",), ("personalization", "gamma0"),
          ("personalization", "update_constant"), ("personalization", "gamma0", "vase")]

hostile_text = st.one_of(
    st.text(max_size=20),
    st.sampled_from(["[/bold]", "[red]x[/red]", "\x1b[31mred", "va\x00se", "$\\foo$", "1e308", "-1e308", ".inf",
                     "nan", "~", "", " ", "v" * 300, "vase\u2028toy", "\u202e", "glass table", "A"]),
)
hostile_number = st.one_of(
    st.integers(min_value=-10**400, max_value=10**400), st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, -1, 1, 2, 100_000, 10**400, 1e300, 1e-300, -0.0, 5e-324, 1.0000001, 2**63]),
)
hostile_value = st.recursive(
    st.one_of(st.none(), st.booleans(), hostile_number, hostile_text),
    lambda inner: st.one_of(st.lists(inner, max_size=5), st.dictionaries(hostile_text, inner, max_size=4)),
    max_leaves=12,
)


def _put(data: dict, where: tuple, value) -> dict:
    data = copy.deepcopy(data)
    data.setdefault("controller", {})
    data.setdefault("personalization", {"gamma0": {"vase": 0.4, "toy": 0.4}})
    node = data
    for key in where[:-1]:
        node = node[key]
    node[where[-1]] = value
    return data


def _check_loaded(path, category: str) -> None:
    try:
        env = load_environment(path)
    except ConfigError as exc:
        message = str(exc)
        assert "\n" not in message and str(path) in message and len(message) < 2000, message
        record(category, "error")
        return
    record(category, "accepted")
    assert 1 <= len(env.obstacles) <= F.MAX_OBSTACLES and F.MIN_HORIZON <= env.controller.horizon <= F.MAX_HORIZON
    assert env.controller.max_steps <= F.MAX_STEPS and F.DT_RANGE[0] <= env.controller.dt <= F.DT_RANGE[1]
    assert len(env.obstacles) * env.controller.horizon <= F.MAX_BARRIER_ROWS
    numbers = [*env.start, *env.goal, env.controller.goal_tolerance, env.controller.u_max]
    numbers += [x for o in env.obstacles for x in (*o.position, o.margin)]
    assert all(np.isfinite(numbers)) and max(abs(x) for x in numbers) <= F.MAX_COORDINATE
    assert all(len(t) <= F.MAX_NAME_CHARS and t.isprintable() for t in env.types)


@settings(max_examples=400, suppress_health_check=list(HealthCheck), **STABLE)
@given(where=st.sampled_from(FIELDS), value=hostile_value)
def test_a_field_replaced_by_anything_loads_within_limits_or_is_one_line(tmp_path_factory, where, value):
    path = tmp_path_factory.mktemp("env") / "e.yaml"
    path.write_text(yaml.safe_dump(_put(GOOD, where, value), allow_unicode=True), encoding="utf-8")
    _check_loaded(path, "environments: a field replaced (hypothesis)")


@settings(max_examples=300, suppress_health_check=list(HealthCheck), **STABLE)
@given(at=st.integers(min_value=0, max_value=len(GOOD_ENV)), cut=st.integers(0, 8),
       junk=st.one_of(st.binary(max_size=12), st.sampled_from([b"[", b"{", b"&a ", b"*a", b"!!python/object:os.system",
                                                               b"\t", b"\r", b"\xef\xbb\xbf", b"<<: ", b"? "])))
def test_bytes_spliced_into_a_file_load_or_are_one_line(tmp_path_factory, at, cut, junk):
    raw = GOOD_ENV.encode()
    path = tmp_path_factory.mktemp("env") / "e.yaml"
    path.write_bytes(raw[:at] + junk + raw[at + cut:])
    _check_loaded(path, "environments: bytes spliced in (hypothesis)")


NAMED = {
    "start velocity 1e308": GOOD_ENV.replace("[-5.0, -5.0, 0.0, 0.0]", "[-5.0, -5.0, 1e308, 0.0]"),
    "margin of 400 digits": GOOD_ENV.replace("margin: 0.5}\n  - {type: toy", "margin: " + "9" * 400 + "}\n"
                                             "  - {type: toy"),
    "margin of 5000 digits": GOOD_ENV.replace("margin: 0.5}\n  - {type: toy", "margin: " + "9" * 5000 + "}\n"
                                              "  - {type: toy"),
    "horizon 100000": GOOD_ENV + "controller: {horizon: 100000}\n",
    "horizon 1": GOOD_ENV + "controller: {horizon: 1}\n",
    "horizon 0": GOOD_ENV + "controller: {horizon: 0}\n",
    "types differing in case alone": GOOD_ENV.replace("type: toy", "type: VASE"),
    "types differing in case, one spaced": GOOD_ENV.replace("type: toy", "type: ' Vase '"),
    "dt 1e300": GOOD_ENV + "controller: {dt: 1e300}\n",
    "goal_tolerance 1e300": GOOD_ENV + "controller: {goal_tolerance: 1.0e+300}\n",
    "max_steps 10**9": GOOD_ENV + "controller: {max_steps: 1000000000}\n",
    "duplicate key": GOOD_ENV + "controller: {horizon: 8}\ncontroller: {horizon: 9}\n",
    "duplicate inner key": GOOD_ENV + "controller: {horizon: 8, horizon: 9}\n",
    "1000 obstacles": "start: [-5, -5, 0, 0]\ngoal: [0, 0]\nobstacles:\n" + "".join(
        f"  - {{type: t{i}, position: [{i % 30}, 5], margin: 0.1}}\n" for i in range(1000)),
    "type of 100000 characters": GOOD_ENV.replace("type: vase", "type: " + "v" * 100_000),
    "ESC in a type": GOOD_ENV.replace("type: vase", 'type: "va\\x1bse"'),
    "NUL in a type": GOOD_ENV.replace("type: vase", 'type: "va\\0se"'),
    "nested 100000 deep": "start: " + "[" * 100_000 + "]" * 100_000 + "\n",
    "python object tag": "!!python/object/apply:os.system ['true']\n",
    "alias bomb": "a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
                  "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nobstacles: &d [*c, *c, *c, *c, *c, *c, *c, *c]\n"
                  "start: [-5, -5, 0, 0]\ngoal: [0, 0]\n",
}


@pytest.mark.parametrize("name", list(NAMED))
def test_named_hostile_environments_are_refused_in_one_line_before_any_episode(tmp_path, monkeypatch, name):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "e.yaml").write_text(NAMED[name], encoding="utf-8")
    outcome, result = invoke("environments: named, through run", "run", "--env", "e.yaml", "--out", "o")
    assert outcome == "error" and result.exit_code == 2, explain(outcome, result)
    assert "e.yaml" in result.stderr and "Episode" not in result.output and not (tmp_path / "o").exists()


def test_the_limits_are_named_in_the_errors(tmp_path):
    expected = {
        "horizon 100000": "field 'controller.horizon': must be at most 100; got 100000",
        "horizon 1": "must be at least 2: with a horizon of one step",
        "horizon 0": "field 'controller.horizon': must be at least 2: with a horizon of one step",
        "types differing in case alone": "field 'obstacles[1].type': 'VASE' differs from type 'vase' only in case",
        "dt 1e300": "field 'controller.dt': must be at most 10; got 1e+300",
        "start velocity 1e308": "field 'start[2]': must be between -100 and 100; got 1e+308",
        "margin of 400 digits": "field 'obstacles[0].margin': must be at most 1000; got a whole number of 400 digits",
        "goal_tolerance 1e300": "field 'controller.goal_tolerance': must be at most 1000",
        "duplicate key": "duplicate key 'controller' (first at line 7)",
        "1000 obstacles": "field 'obstacles': at most 200 obstacles; got 1000",
        "type of 100000 characters": "field 'obstacles[0].type': must be at most 64 characters; got 100000",
        "ESC in a type": "must not hold control characters; got U+001B at position 3",
        "NUL in a type": "must not hold control characters; got U+0000 at position 3",
        "nested 100000 deep": "nested too deeply",
    }
    for name, words in expected.items():
        path = tmp_path / f"{len(words)}.yaml"
        path.write_text(NAMED[name], encoding="utf-8")
        with pytest.raises(ConfigError) as info:
            load_environment(path)
        assert words in str(info.value), (name, str(info.value))


def test_an_exponent_without_a_dot_is_a_number_and_a_quoted_one_is_text(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_text(GOOD_ENV.replace("margin: 0.5}\n  - {type: toy", "margin: 5e-1}\n  - {type: toy")
                    + "controller: {dt: 2E-1}\n")
    env = load_environment(path)
    assert env.obstacles[0].margin == 0.5 and env.controller.dt == 0.2
    path.write_text(GOOD_ENV.replace("margin: 0.5}\n  - {type: toy", "margin: '5e-1'}\n  - {type: toy"))
    with pytest.raises(ConfigError, match=r"must be a number; got '5e-1' \(text\)"):
        load_environment(path)


def test_a_type_that_is_markup_or_mathtext_is_accepted_and_shown_as_written(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "e.yaml").write_text(GOOD_ENV.replace("type: vase", 'type: "[/bold]"').replace(
        "type: toy,", 'type: "$\\\\foo$",'), encoding="utf-8")
    outcome, result = invoke("environments: markup in types, through run", "run", "--env", "e.yaml", "--out", "o",
                             "--gamma", "[/bold]=0.3")
    assert outcome == "accepted", explain(outcome, result)
    assert "min clearance [/bold]" in result.output and "min clearance $\\foo$" in result.output
    picture, = (tmp_path / "o").glob("run-T-*.png")
    assert picture.read_bytes()[:4] == b"\x89PNG"


coordinate = st.floats(-F.MAX_COORDINATE, F.MAX_COORDINATE)


@settings(max_examples=40, suppress_health_check=list(HealthCheck), **STABLE)
@given(start=st.tuples(coordinate, coordinate, st.floats(-F.MAX_SPEED, F.MAX_SPEED),
                       st.floats(-F.MAX_SPEED, F.MAX_SPEED)),
       goal=st.tuples(coordinate, coordinate),
       obstacles=st.lists(st.tuples(coordinate, coordinate, st.floats(1e-3, F.MAX_COORDINATE)), min_size=1, max_size=4),
       dt=st.floats(*F.DT_RANGE), u_max=st.floats(1e-3, F.MAX_U), tolerance=st.floats(1e-3, F.MAX_COORDINATE),
       horizon=st.integers(F.MIN_HORIZON, 12), gamma=st.floats(0.01, 1.0), q=st.floats(*F.WEIGHT_RANGE),
       r=st.floats(F.MIN_INPUT_WEIGHT, F.WEIGHT_RANGE[1]))
def test_extreme_environments_within_the_limits_run_and_give_standard_json(start, goal, obstacles, dt, u_max,
                                                                           tolerance, horizon, gamma, q, r):
    """Whatever the limits allow, the control loop runs to an end and its record is standard JSON."""
    import json

    from chatmpc_cli.environment_file import parse_environment
    from chatmpc_cli.episode import run_episode
    from chatmpc_cli.files import json_text

    data = {"start": list(start), "goal": list(goal),
            "obstacles": [{"type": f"t{i % 2}", "position": [x, y], "margin": m} for i, (x, y, m) in enumerate(obstacles)],
            "controller": {"dt": dt, "u_max": u_max, "goal_tolerance": tolerance, "horizon": horizon, "max_steps": 30,
                           "Q": [q] * 4, "R": [r] * 2},
            "personalization": {"gamma0": gamma}}
    try:
        env = parse_environment(data)
    except ConfigError:
        record("environments: extreme within limits, through the control loop", "error")
        return
    episode = run_episode(env)
    assert episode.steps <= 30
    json.loads(json_text(episode.to_dict()), parse_constant=lambda c: pytest.fail(f"non-standard JSON {c}"))
    record("environments: extreme within limits, through the control loop", "accepted")


@pytest.mark.slow
def test_ctrl_c_stops_a_long_run_at_once_and_writes_nothing_half_done(tmp_path):
    import signal
    import sys
    import time

    pexpect = pytest.importorskip("pexpect")
    # u_max so small that the goal is out of reach: all 1000 steps run, unless interrupted
    (tmp_path / "long.yaml").write_text(GOOD_ENV + "controller: {horizon: 100, max_steps: 1000, u_max: 1e-4}\n")
    child = pexpect.spawn(sys.executable, ["-m", "chatmpc_cli", "run", "--env", "long.yaml", "--out", "o",
                                           "--json", "r.json"], cwd=str(tmp_path), env={**this_checkout(), "TERM": "xterm"},
                          encoding="utf-8", timeout=120, dimensions=(40, 200))
    child.expect("Running in T")                         # the progress bar: the episode is under way
    child.kill(signal.SIGINT)
    sent = time.monotonic()
    child.expect(pexpect.EOF)
    child.close()
    text = child.before
    record("environments: Ctrl-C in a long run", "interrupted" if child.exitstatus == 130 else "messy")
    assert child.exitstatus == 130 and "the episode was stopped" in text and "Traceback" not in text, text
    assert time.monotonic() - sent < 10
    assert not (tmp_path / "r.json").exists() and not list(tmp_path.glob("**/*.tmp"))
