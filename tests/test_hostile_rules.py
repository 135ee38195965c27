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
