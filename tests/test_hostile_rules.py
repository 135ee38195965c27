"""Hostile battery: one rule per input, the same for environment files, profiles,
options and slash commands (the update constant, the updater's name, type names
whatever their case, the profile's check, several assignments in one /set)."""

from __future__ import annotations

import pytest

from chatmpc_cli.environment import ConfigError
from chatmpc_cli.environment_file import load_environment
from hostile import GOOD_ENV, explain, invoke

BAD_CONSTANTS = ["1e23", "100.5", "0", "-2", "nan", "inf"]
COMMANDS = {
    "chat": ["chat", "--env", "A", "--no-preview"],
    "replay": ["replay", "p.txt", "--env", "A"],
    "interpret": ["interpret", "--env", "A", "Separate from the vase."],
    "study": ["study", "--env", "A", "--users", "2", "--random", "0"],
}


@pytest.mark.parametrize("command", sorted(COMMANDS))
@pytest.mark.parametrize("constant", BAD_CONSTANTS)
def test_update_constant_option_keeps_the_file_fields_limit_on_every_command(tmp_path, monkeypatch, command,
                                                                             constant):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.txt").write_text("Separate from the vase.\n")
    outcome, result = invoke("rules: --update-constant", *COMMANDS[command], "--update-constant", constant)
    assert outcome == "error" and result.exit_code == 2, explain(outcome, result)
    assert "--update-constant" in result.stderr and "at most 100" in result.stderr, explain(outcome, result)
    assert not (tmp_path / "chatmpc-out").exists()


@pytest.mark.parametrize("constant", ["1e23", "100.5", "0", "-2", ".nan", ".inf", "1"])
def test_update_constant_field_says_the_same_limit(tmp_path, constant):
    path = tmp_path / "e.yaml"
    path.write_text(GOOD_ENV + f"personalization: {{update_constant: {constant}}}\n")
    with pytest.raises(ConfigError) as caught:
        load_environment(path)
    message = str(caught.value)
    assert "personalization.update_constant" in message and "above 1" in message and "at most 100" in message


def test_the_limit_itself_is_allowed_in_the_file_and_the_option(tmp_path, monkeypatch):
    path = tmp_path / "e.yaml"
    path.write_text(GOOD_ENV + "personalization: {update_constant: 100}\n")
    assert load_environment(path).update_constant == {"vase": 100.0, "toy": 100.0}
    monkeypatch.chdir(tmp_path)
    outcome, result = invoke("rules: --update-constant", "interpret", "--env", str(path), "--update", "paper",
                             "--update-constant", "100", "--json", "Separate from the vase.")
    assert outcome == "accepted", explain(outcome, result)


@pytest.mark.parametrize("command", sorted(COMMANDS))
@pytest.mark.parametrize("name", ["", " "])
def test_an_empty_updater_name_is_refused_naming_the_updaters(tmp_path, monkeypatch, command, name):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.txt").write_text("Separate from the vase.\n")
    outcome, result = invoke("rules: --update", *COMMANDS[command], "--update", name)
    assert outcome == "error" and result.exit_code == 2, explain(outcome, result)
    assert f"--update {name!r}: expected paper, additive, adaptive" in result.stderr, explain(outcome, result)
    assert not (tmp_path / "chatmpc-out").exists()


def test_a_session_refuses_an_empty_updater_name():
    from chatmpc_cli.session import Session

    with pytest.raises(ValueError, match="unknown updater ''"):
        Session(load_environment("A"), updater="", draw=False)


PROFILE = {"format": 1, "created": "2026-01-01T00:00:00+00:00", "environment": "A",
           "theta": {"VASE": 0.2, " Toy ": 0.8}, "gamma0": {"Vase": 0.4, "toy": 0.4},
           "updater_state": {"VASE": {"last": -1, "high": 0.4}}}


def test_file_keys_name_types_whatever_their_case(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_text(GOOD_ENV + "personalization: {gamma0: {VASE: 0.2, Toy: 0.8}, update_constant: {TOY: 3}}\n")
    env = load_environment(path)
    assert env.gamma0 == {"vase": 0.2, "toy": 0.8} and env.update_constant == {"vase": 2.0, "toy": 3.0}
    path.write_text(GOOD_ENV + "personalization: {gamma0: {vase: 0.2, VASE: 0.3}}\n")
    with pytest.raises(ConfigError, match=r"field 'personalization.gamma0': 'VASE' and 'vase' both name type 'vase'"):
        load_environment(path)


def test_profile_keys_name_types_whatever_their_case(tmp_path):
    import json

    from chatmpc_cli.session import open_session

    path = tmp_path / "p.json"
    path.write_text(json.dumps(PROFILE))
    session, remarks = open_session(load_environment("A"), path, out=tmp_path)
    assert session.theta == {"vase": 0.2, "toy": 0.8} and session.gamma0 == {"vase": 0.4, "toy": 0.4}
    assert set(session.update_state) == {"vase"} and not any("moved it" in r for r in remarks)
    session.save()
    assert json.loads(path.read_text())["theta"] == {"vase": 0.2, "toy": 0.8}


@pytest.mark.parametrize("state", [{"vase": {"last": 5}}, {"vase": {"exponent": -1}}, {"vase": []}])
def test_chat_and_replay_find_the_same_profile_corrupt(tmp_path, monkeypatch, state):
    """One check: what chat moves aside as corrupt (a note, the file kept beside), replay
    refuses with the same reason and leaves where it is."""
    import json

    from chatmpc_cli.session import open_session

    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.txt").write_text("/set vase=0.3\n")
    content = json.dumps({**PROFILE, "updater_state": state})
    (tmp_path / "r.json").write_text(content)
    outcome, result = invoke("rules: profile", "replay", "p.txt", "--env", "A", "--profile", "r.json")
    assert outcome == "error" and "field 'updater_state.vase" in result.stderr, explain(outcome, result)
    assert (tmp_path / "r.json").read_text() == content and not (tmp_path / "chatmpc-out").exists()
    (tmp_path / "c.json").write_text(content)
    session, remarks = open_session(load_environment("A"), tmp_path / "c.json", out=tmp_path)
    assert "field 'updater_state.vase" in remarks[0] and "moved it to" in remarks[0]
    assert [p.read_text() for p in tmp_path.glob("c.json.bak-*")] == [content]


class _SetProbe:
    """The chat's /set on a real session; what it says is kept, the trial after a change is not run."""

    def __init__(self, env_text: str | None = None, tmp_path=None):
        from chatmpc_cli.chat_commands import SlashCommands
        from chatmpc_cli.session import Session

        env = load_environment("A")
        if env_text is not None:
            (tmp_path / "g.yaml").write_text(env_text)
            env = load_environment(tmp_path / "g.yaml")
        self.session, self.problems, self.changes = Session(env, draw=False), [], []
        self.command = SlashCommands.command.__get__(self)
        self.set = SlashCommands.set.__get__(self)
        self.problem, self.after_change = self.problems.append, self.changes.append


GLASS = GOOD_ENV.replace("type: toy,  position", "type: glass table, position")


@pytest.mark.parametrize("line, theta", [
    ("/set vase=0.3 toy=0.2", {"vase": 0.3, "toy": 0.2}),
    ("/set vase=0.3, toy=0.2", {"vase": 0.3, "toy": 0.2}),
    ("/set VASE = 0.3 ,Toy=0.2,", {"vase": 0.3, "toy": 0.2}),
    ("/set toy=0.2", {"vase": 0.4, "toy": 0.2}),
])
def test_one_set_sets_several_types_in_one_change(line, theta):
    probe = _SetProbe()
    probe.command(line)
    assert not probe.problems and probe.session.theta == theta and len(probe.changes) == 1
    assert probe.session.history[-1].kind == "set"


def test_several_assignments_with_a_type_name_holding_spaces(tmp_path):
    probe = _SetProbe(GLASS, tmp_path)
    probe.command("/set glass table=0.3 vase=0.2")
    assert not probe.problems and probe.session.theta == {"vase": 0.2, "glass table": 0.3}
    probe.command("/set Glass  Table=0.5")
    assert probe.session.theta == {"vase": 0.2, "glass table": 0.5}


@pytest.mark.parametrize("line, words", [
    ("/set vase=0.3 cat=0.2", "no obstacle of type 'cat' in environment A; types are vase, toy"),
    ("/set vase=0.3 toy=1.5", "gamma for toy must lie in [0.01, 1]"),
    ("/set vase=0.3 toy", "vase: '0.3 toy' is not a number; give several as TYPE=VALUE separated by spaces or commas"),
    ("/set vase=0.3toy=0.2", "vase: '0.3toy' is not a number; give several as TYPE=VALUE"),
    ("/set vase=0.3 vase=0.2", "gamma for vase is given twice (0.3 and 0.2)"),
    ("/set vase", "usage: /set TYPE=VALUE, for example /set vase=0.3; several as TYPE=VALUE"),
])
def test_several_assignments_all_or_nothing_saying_which_part_is_wrong(line, words):
    probe = _SetProbe()
    probe.command(line)
    assert len(probe.problems) == 1 and words in probe.problems[0], probe.problems
    assert probe.session.theta == {"vase": 0.4, "toy": 0.4} and not probe.changes


def test_a_prompt_file_sets_several_types_as_the_chat_does(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.txt").write_text("/set vase=0.3 toy=cat\n")
    outcome, result = invoke("rules: /set", "replay", "p.txt", "--env", "A")
    assert outcome == "error" and "p.txt: line 1: /set" in result.stderr, explain(outcome, result)
    assert "'cat' is not a number" in result.stderr and not (tmp_path / "chatmpc-out").exists()
    (tmp_path / "p.txt").write_text("/set vase=0.3 cat=0.2\n")
    outcome, result = invoke("rules: /set", "replay", "p.txt", "--env", "A")
    assert outcome == "error" and "line 1: /set: no obstacle of type 'cat'" in result.stderr, explain(outcome, result)
    (tmp_path / "p.txt").write_text("/set vase=0.3, toy=0.2\n")
    outcome, result = invoke("rules: /set", "replay", "p.txt", "--env", "A", "--json", "r.json")
    assert outcome == "accepted", explain(outcome, result)
    import json

    trials = json.loads((tmp_path / "r.json").read_text())
    assert '"gamma": {"vase": 0.3, "toy": 0.2}' in json.dumps(trials)


def test_every_process_the_tests_start_runs_this_checkout():
    """A chatmpc process started by a test gets ``conftest.this_checkout()``'s environment,
    so that it runs the checkout the tests run in, not an installed chatmpc_cli."""
    import ast
    from pathlib import Path

    missing = []
    for path in sorted(Path(__file__).parent.glob("*.py")):
        source = path.read_text(encoding="utf-8")
        tree = ast.parse(source)
        from_helper = {t.id for node in ast.walk(tree) if isinstance(node, ast.Assign)
                       and "this_checkout(" in ast.get_source_segment(source, node.value)
                       for t in node.targets if isinstance(t, ast.Name)}
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and "'chatmpc_cli'" in ast.dump(node) and "'-m'" in ast.dump(node):
                env = next((k.value for k in node.keywords if k.arg == "env"), None)
                text = "" if env is None else ast.get_source_segment(source, env)
                if "this_checkout(" not in text and text not in from_helper:
                    missing.append(f"{path.name}:{node.lineno}")
    assert not missing, f"processes started without this_checkout(): {', '.join(missing)}"


def test_a_type_name_in_another_script_is_drawn_without_glyph_warnings(tmp_path):
    from conftest import chatmpc

    (tmp_path / "e.yaml").write_text(GOOD_ENV.replace("type: vase", "type: 花瓶").replace("type: toy", "type: игрушка"))
    result = chatmpc("run", "--env", "e.yaml", "--out", "o", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert "Glyph" not in result.stderr and "missing from font" not in result.stderr, result.stderr
    (picture,) = (tmp_path / "o").glob("run-T-*.png")
    assert picture.stat().st_size > 0


def test_the_pictures_fall_back_to_a_font_that_has_every_glyph():
    import matplotlib
    from matplotlib import font_manager
    from matplotlib.ft2font import FT2Font

    from chatmpc_cli.render import _pyplot

    _pyplot()
    families = matplotlib.rcParams["font.family"]
    assert families[0] == "DejaVu Sans" and len(families) > 1
    fonts = [FT2Font(font_manager.findfont(font_manager.FontProperties(family=[f]), fallback_to_default=False))
             for f in families]
    assert all(any(ord(ch) in f.get_charmap() for f in fonts) for ch in "花瓶игрушка")
