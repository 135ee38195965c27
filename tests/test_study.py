"""Simulated users, random environments and the study's loop, in process."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.parts import Parts
from chatmpc_cli.session import Session
from chatmpc_cli.study import Episodes, StudySettings, run_loop, run_user, seeds, summarize
from chatmpc_cli.study_envs import random_environment, study_environments
from chatmpc_cli.users import Behaviour, SimulatedUser, draw_user, load_phrase_bank, typo
from conftest import chatmpc

EXACT = Behaviour(pair_rate=0.0, typo_rate=0.0, off_topic_rate=0.0, wrong_rate=0.0)


@pytest.fixture(scope="module")
def parts():
    return Parts()


@pytest.fixture(scope="module")
def bank():
    return load_phrase_bank()


# ------------------------------------------------------------------ the users

def test_phrase_bank_has_every_kind_of_sentence(bank):
    assert len(bank.away) > 30 and len(bank.closer) > 30 and len(bank.off_topic) > 20
    assert set(bank.pair) == {(-1, -1), (-1, 1), (1, -1), (1, 1)}
    assert all(s.count("{obj}") == 1 for s in bank.away + bank.closer)


def test_typo_changes_one_word_of_four_letters_or_more():
    rng = np.random.default_rng(3)
    text = "Keep well away from the glass table."
    for _ in range(50):
        changed = typo(text, rng)
        a, b = text.split(" "), changed.split(" ")
        assert len(a) == len(b) and sum(x != y for x, y in zip(a, b)) <= 1
        (k,) = [i for i, (x, y) in enumerate(zip(a, b)) if x != y] or [None]
        assert k is None or (len(a[k]) >= 4 and a[k][0] == b[k][0])


def test_a_drawn_user_is_satisfied_at_its_hidden_theta(parts):
    env = load_environment("B")
    episodes = Episodes(parts)
    for i in range(6):
        user = draw_user(i, env.name, env.types, env.gamma0, episodes.probe(env), seeds(0, 2, i))
        e = episodes.run(env, user.theta_star)
        assert e.reached_goal and e.softened_steps == 0
        assert user.satisfied(e.min_clearance_by_type())
        for t, band in user.bands.items():
            if band is None:
                assert user.theta_star[t] == env.gamma0[t]      # indifferent: never asked about, stays
            else:
                assert 0.05 <= band[1] - band[0] <= 0.4 and band[0] >= 0.0
        assert any(b is not None for b in user.bands.values())


def test_a_band_never_reaches_below_the_margin():
    # A probe (plumbing only) whose run passes 3 cm from the vase: the band's lower edge is 0 m,
    # not 3 cm minus a half-width of at least 5 cm.
    def probe(gamma):
        return {"vase": 0.03, "toy": 0.5}, True, 0

    for i in range(20):
        user = draw_user(i, "A", ("vase", "toy"), {"vase": 0.4, "toy": 0.4}, probe, np.random.default_rng(i),
                         Behaviour(indifferent_rate=0.0))
        low, high = user.bands["vase"]
        assert low == 0.0 and 0.08 <= high <= 0.23
        assert user.bands["toy"][0] > 0.25


def test_the_user_speaks_about_the_type_furthest_out(bank):
    user = SimulatedUser(0, "A", {"vase": 0.2, "toy": 0.3}, {"vase": (1.0, 1.2), "toy": (0.6, 0.8)},
                         behaviour=EXACT)
    rng = np.random.default_rng(0)
    said = user.says({"vase": 0.915, "toy": 0.9}, rng, bank)          # vase 0.085 too close, toy 0.1 too far
    assert said.marker == {"vase": 0, "toy": +1} and said.kind == "one" and "toy" in said.text
    said = user.says({"vase": 0.5, "toy": 0.9}, rng, bank)
    assert said.marker == {"vase": -1, "toy": 0} and "vase" in said.text
    assert user.says({"vase": 1.1, "toy": 0.7}, rng, bank) is None     # satisfied: says nothing
    pairs = SimulatedUser(0, "A", {}, user.bands, behaviour=Behaviour(pair_rate=1.0, typo_rate=0.0,
                                                                      off_topic_rate=0.0, wrong_rate=0.0))
    said = pairs.says({"vase": 0.5, "toy": 0.9}, rng, bank)
    assert said.kind == "pair" and said.marker == {"vase": -1, "toy": +1}
    assert "vase" in said.text and "toy" in said.text


def test_slips_and_off_topic_sentences_carry_their_true_marker(bank):
    bands = {"vase": (1.0, 1.2), "toy": None}
    wrong = SimulatedUser(0, "A", {}, bands, behaviour=Behaviour(wrong_rate=1.0, off_topic_rate=0.0, typo_rate=0))
    said = wrong.says({"vase": 0.5, "toy": 0.9}, np.random.default_rng(1), bank)
    assert said.kind == "wrong" and said.marker == {"vase": +1, "toy": 0} and said.wish == {"vase": -1}
    off = SimulatedUser(0, "A", {}, bands, behaviour=Behaviour(off_topic_rate=1.0))
    said = off.says({"vase": 0.5, "toy": 0.9}, np.random.default_rng(1), bank)
    assert said.kind == "off topic" and said.marker == {"vase": 0, "toy": 0} and said.text in bank.off_topic


def test_a_user_told_a_type_is_at_its_bound_asks_about_another_or_gives_up(bank):
    user = SimulatedUser(0, "A", {}, {"vase": (1.0, 1.2), "toy": (0.1, 0.2)}, behaviour=EXACT)
    rng = np.random.default_rng(0)
    clearance = {"vase": 0.9, "toy": 0.5}                   # toy 0.3 too far (furthest), vase 0.1 too close
    assert user.says(clearance, rng, bank).marker == {"vase": 0, "toy": +1}
    said = user.says(clearance, rng, bank, at_bound={"toy": +1})
    assert said.marker == {"vase": -1, "toy": 0}
    assert user.says(clearance, rng, bank, at_bound={"toy": -1}).marker["toy"] == +1   # the other way is open
    assert user.says({"vase": 1.1, "toy": 0.5}, rng, bank, at_bound={"toy": +1}) is None


def test_in_the_loop_a_user_stops_asking_for_a_gamma_at_its_bound(parts):
    """Environment A, the toy wanted at 0.0-0.1 m: from gamma_toy 0.8 "closer" takes it to its
    bound 1, where the toy is still passed at 0.5 m; told so, the user gives up."""
    user = SimulatedUser(0, "A", {}, {"vase": None, "toy": (0.0, 0.1)}, behaviour=EXACT)
    result = run_loop(user, load_environment("A"), "adaptive", StudySettings(budget=8, oracle=True), parts,
                      Episodes(parts), np.random.default_rng(0), theta={"vase": 0.2, "toy": 0.8})
    assert [t["gamma"]["toy"] for t in result["trials"]] == [0.8, 1.0]
    assert result["trials"][-1]["outcome"] == {"toy": "at bound"}
    assert result["gave_up"] and not result["satisfied"] and result["prompts"] == 1


RANDOM_048 = """name: random-048
start: [-5.605, -4.055, 0, 0]
goal: [0, 0]
obstacles:
  - {type: lamp, position: [-1.562, -0.606], margin: 0.691}
  - {type: chair, position: [-0.231, -2.074], margin: 0.738}
  - {type: chair, position: [-4.439, -2.683], margin: 0.618}
personalization:
  gamma0: {lamp: 0.4, chair: 0.4}
"""


def test_softened_steps_outside_every_margin_are_no_barrier_violation(parts, tmp_path):
    """Seed 0's random-048: at gamma_lamp 0.2 the robot threads the 0.54 m gap between the lamp's
    and a chair's margins; for 8 steps no plan meets every decay condition over the horizon and
    the barrier is softened, but the robot never enters a margin (h >= 0 all along)."""
    (tmp_path / "random-048.yaml").write_text(RANDOM_048)
    env = load_environment(str(tmp_path / "random-048.yaml"))
    e = Episodes(parts).run(env, {"lamp": 0.2, "chair": 0.4})
    assert e.softened_steps > 0 and e.steps_inside_margin == 0 and e.clearance.min() > -1e-6
    inside = replace(e, clearance=e.clearance - 0.2)            # the same run 0.2 m closer: inside
    assert inside.steps_inside_margin == int(np.sum(e.clearance.min(axis=1) < 0.2))


# ------------------------------------------------------------------ environments

def test_random_environments_are_seeded_and_start_and_goal_are_clear(parts):
    assert random_environment(5, 0) == random_environment(5, 0)
    assert random_environment(5, 0) != random_environment(5, 1)
    for k in range(20):
        env = random_environment(k, 0)
        assert 1 <= len(env.obstacles) <= 5 and 1 <= len(env.types) <= 3
        for o in env.obstacles:
            assert o.clearance(np.array(env.start[:2])) >= 0.5 and o.clearance(np.zeros(2)) >= 0.5
    envs = study_environments([load_environment("A")], 3, 0, Episodes(parts))
    assert [e.name for e in envs] == ["A", "random-000", "random-001", "random-002"]
    for e in envs[1:]:
        episode = Episodes(parts).run(e, e.gamma0)
        assert episode.reached_goal and episode.softened_steps == 0


# ------------------------------------------------------------------ the loop

TOY = SimulatedUser(0, "A", {"vase": 0.2, "toy": 0.28}, {"vase": None, "toy": (0.65, 0.75)}, behaviour=EXACT)


@pytest.mark.parametrize("reader", ["oracle", "interpreter"])
def test_paper_oscillates_on_the_toy_example_and_adaptive_reaches_the_band(parts, reader):
    """Environment A, gamma_vase = 0.2, the toy wanted at 0.65-0.75 m: the toy is passed at 0.567 m
    with gamma 0.4 and at 0.915 m with 0.2, so the paper's rule goes 0.4 -> 0.2 -> 0.4 ... for ever;
    adaptive bisects the bracket [0.2, 0.4] in log gamma and gets 0.740 m at 0.283."""
    env = load_environment("A")
    settings = StudySettings(budget=8, oracle=reader == "oracle")
    episodes = Episodes(parts)
    out = {}
    for name in ("paper", "adaptive"):
        rng = np.random.default_rng(0)
        out[name] = run_loop(TOY, env, name, settings, parts, episodes, rng, theta={"vase": 0.2, "toy": 0.4})
    paper = [t["gamma"]["toy"] for t in out["paper"]["trials"]]
    clear = [t["clearance"]["toy"] for t in out["paper"]["trials"]]
    if reader == "oracle":
        assert paper == [0.4, 0.2] * 4 + [0.4] and not out["paper"]["satisfied"]
        assert clear[:3] == pytest.approx([0.567, 0.915, 0.567], abs=2e-3)
    else:   # whatever the interpreter misreads, the paper's rule stays on its grid
        assert all(any(abs(g - 0.4 * 2.0**k) < 1e-9 for k in range(-6, 2)) for g in paper)
        assert not out["paper"]["satisfied"]
    adaptive = out["adaptive"]
    assert adaptive["satisfied"]
    if reader == "oracle":
        assert [t["gamma"]["toy"] for t in adaptive["trials"]] == pytest.approx([0.4, 0.2, 0.2 * 2**0.5])
        assert adaptive["trials"][-1]["clearance"]["toy"] == pytest.approx(0.740, abs=2e-3)
        assert [t["outcome"] for t in adaptive["trials"]] == [{}, {"toy": "as asked"}, {"toy": "as asked"}]


def test_the_paper_sentences_through_a_session_oscillate_and_adaptive_settles(parts):
    env = load_environment("A")
    away, closer = "Separate from the toy.", "You don't have to be so careful about the toy."
    paths = {}
    for name in ("paper", "adaptive"):
        session = Session(env, parts=parts, theta={"vase": 0.2, "toy": 0.4}, draw=False, updater=name)
        for prompt in (away, closer, away, closer):
            session.prompt(prompt)
        paths[name] = [h.gamma_after["toy"] for h in session.history]
    assert paths["paper"] == pytest.approx([0.2, 0.4, 0.2, 0.4])
    assert paths["adaptive"] == pytest.approx([0.2, 0.2 * 2**0.5, 0.2 * 2**0.25, 0.2 * 2**0.375])


def test_a_user_gives_the_same_record_whatever_ran_before(parts):
    env = load_environment("B")
    settings = StudySettings(users=3, oracle=True, budget=4)
    alone = run_user(settings, 2, env, Parts())
    for i in range(2):
        run_user(settings, i, env, parts)
    assert json.dumps(run_user(settings, 2, env, parts)) == json.dumps(alone)


def test_summary_rows_count_what_happened():
    def result(satisfied, prompts, errors=0):
        return {"satisfied": satisfied, "prompts": prompts, "interpreter_errors": errors, "reversals": 0,
                "barrier_violations": 0, "trials": []}
    users = [{"environment": "A", "results": {"paper": result(True, 0), "adaptive": result(True, 0)}},
             {"environment": "A", "results": {"paper": result(False, 8, 2), "adaptive": result(True, 3, 1)}},
             {"environment": "B", "results": {"paper": result(True, 2), "adaptive": result(True, 1)}}]
    rows = {(r["update"], r["environment"]): r for r in summarize(users, ["paper", "adaptive"], ["A", "B"])}
    assert rows["paper", "all"]["satisfied"] == 2 and rows["paper", "all"]["satisfied_fraction"] == pytest.approx(2 / 3)
    assert rows["paper", "all"]["median_prompts"] == 1.0 and rows["paper", "all"]["interpreter_errors"] == 2
    assert rows["adaptive", "A"]["median_prompts"] == 1.5 and rows["adaptive", "B"]["users"] == 1


# ------------------------------------------------------------------ the command

@pytest.mark.parametrize("args, message", [
    (["--users", "0"], "--users 0: must be at least 1"),
    (["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "--workers and --scheduler"),
    (["--scheduler", "127.0.0.1:8786"], "expected an address such as tcp://"),
    (["--update", "paper", "--update", "multiplicative"], "names an updater twice"),
    (["--update", "fancy"], "--update 'fancy': expected paper, additive, adaptive"),
    (["--budget", "0"], "--budget 0"),
    (["--env", "nowhere.yaml"], "no such environment file"),
])
def test_bad_options_get_one_line_and_exit_2_before_any_work(tmp_path, args, message):
    result = chatmpc("study", "--out", tmp_path / "s", *args, cwd=tmp_path)
    assert result.returncode == 2 and message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr
    assert not (tmp_path / "s").exists()


def test_a_json_path_that_cannot_be_written_is_refused_before_any_user(tmp_path):
    (tmp_path / "f").write_text("")
    result = chatmpc("study", "--env", "A", "--users", "2", "--budget", "1", "--oracle", "--out", tmp_path / "s",
                     "--json", tmp_path / "f" / "x.json", cwd=tmp_path)
    assert result.returncode == 2 and "--json" in result.stderr and "which is a regular file" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and not (tmp_path / "s").exists()


def test_a_study_that_finished_no_user_starts_afresh_without_resume(tmp_path):
    """Its scheduler unreachable, a study leaves only its settings: the same command again, with the
    address put right, is not told the folder 'already holds a study'; one with users still is."""
    from chatmpc_cli.study_dask import StudyError, StudyStore

    settings = StudySettings(("A",), 0, 2, ("paper",), 1, 0, True, None, None).to_dict()
    store = StudyStore(tmp_path / "s")
    assert store.open(settings, resume=False) == {}
    assert store.open({**settings, "users": 3}, resume=False) == {}       # nothing finished: nothing lost
    assert json.loads(store.settings_path.read_text())["users"] == 3
    store.users_path.write_text(json.dumps({"index": 0}) + "\n")
    with pytest.raises(StudyError, match="already holds a study"):
        store.open(settings, resume=False)


def test_a_finished_study_is_not_overwritten_without_resume(tmp_path):
    args = ("study", "--env", "A", "--users", "2", "--budget", "2", "--oracle", "--out", tmp_path / "s")
    first = chatmpc(*args, "--json", tmp_path / "a.json", cwd=tmp_path)
    assert first.returncode == 0, first.stderr
    again = chatmpc(*args, cwd=tmp_path)
    assert again.returncode == 2 and "already holds a study: --resume continues it" in again.stderr
    other = chatmpc("study", "--env", "A", "--users", "3", "--budget", "2", "--oracle", "--out", tmp_path / "s",
                    "--resume", cwd=tmp_path)
    assert other.returncode == 2 and "other settings (field 'users': 2 there, 3 here)" in other.stderr
    record = json.loads((tmp_path / "a.json").read_text())
    assert {"update", "environment", "users", "satisfied", "satisfied_fraction", "median_prompts",
            "barrier_violations", "interpreter_errors"} <= set(record["summary"][0])
    assert [u["index"] for u in record["users"]] == [0, 1]
    for name in ("report.md", "curve.png", "prompts.png", "summary.json", "users.jsonl", "settings.json"):
        assert (tmp_path / "s" / name).exists(), name
    report = (tmp_path / "s" / "report.md").read_text()
    assert "| paper | 2 |" in report and "ending in a two-θ oscillation" in report and "![curve](curve.png)" in report


def test_oscillation_is_two_thetas_back_and_forth():
    from chatmpc_cli.study_report import oscillates

    def result(*toys):
        return {"trials": [{"gamma": {"vase": 0.2, "toy": g}} for g in toys]}
    assert oscillates(result(0.4, 0.2, 0.4, 0.2, 0.4))
    assert not oscillates(result(0.4, 0.2, 0.283, 0.238))
    assert not oscillates(result(0.4, 0.2, 0.4))


def test_json_to_standard_output_is_the_record_alone(tmp_path):
    """--json -: standard output holds the JSON record and nothing else (the summary, the
    picture paths and anything a library might print go elsewhere); the same on --resume."""
    for extra in ([], ["--resume"]):
        done = chatmpc("study", "--users", 4, "--random", 1, "--oracle", "--budget", 3, "--out", tmp_path / "s",
                       "--json", "-", *extra)
        assert done.returncode == 0, done.stderr
        record = json.loads(done.stdout)
        assert len(record["users"]) == 4 and record["summary"]
        assert "users" in done.stderr and "report" in done.stderr
        assert "DTRTRS" not in done.stdout + done.stderr        # LAPACK's complaint about an empty system
