"""The personalization loop as a library: theta, history, profile, prompt files, report.

Most tests use a small stand-in interpreter with the real one's ``interpret``
signature, so that they run without the sentence model; the model itself is
exercised end to end in test_chat.py and test_replay.py.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

from chatmpc_cli import files as files_module
from chatmpc_cli.environment import ConfigError
from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.interpreter import Intent, Interpretation, PromptError, check_prompt, update_theta
from chatmpc_cli.files import write_atomic
from chatmpc_cli.profile import PROFILE_FORMAT, ProfileError, read_profile
from chatmpc_cli.replay import PromptFileError, markdown_report, read_prompt_file
from chatmpc_cli.changes import SessionError
from chatmpc_cli.session import Session, open_session
from conftest import ROOT

KITCHEN = ROOT / "tests" / "data" / "kitchen.yaml"


class KeywordInterpreter:
    """Stand-in for Interpreter: 'away from X' gives -1 for X, 'closer to X' +1."""

    def __init__(self, types, model=None):
        self.types = tuple(types)
        self.loaded = False

    def load(self):
        self.loaded = True
        return self

    def with_types(self, types):
        return KeywordInterpreter(types)

    def extract(self, prompt):
        text = check_prompt(prompt)
        marker = {t: 0 for t in self.types}
        for t in self.types:
            if f"away from the {t}" in text:
                marker[t] = -1
            elif f"closer to the {t}" in text:
                marker[t] = +1
        return Intent(text, marker, "no change" if not any(marker.values()) else "ok")

    def interpret(self, prompt, theta, update_constant, mode="multiplicative", gamma_min=0.01):
        intent = self.extract(prompt)
        text, marker = intent.prompt, intent.marker
        before = {t: float(theta[t]) for t in self.types}
        after, notes = update_theta(before, marker, update_constant, mode, gamma_min)
        note = "; ".join(notes) or ("no change" if not any(marker.values()) else "ok")
        return Interpretation(text, marker, before, after, note)


@pytest.fixture(scope="module")
def env_a():
    return load_environment("A")


@pytest.fixture(scope="module")
def env_b():
    return load_environment("B")


def make(env, tmp_path, **kwargs):
    kwargs.setdefault("draw", False)
    return Session(env, out=tmp_path / "out", profile=tmp_path / "out" / "profile.json",
                   interpreter=KeywordInterpreter(env.types), **kwargs)


def profile_of(tmp_path):
    return json.loads((tmp_path / "out" / "profile.json").read_text())


def test_the_loop_carries_theta_from_prompt_to_trial_and_records_history(env_a, tmp_path):
    s = make(env_a, tmp_path)
    t1 = s.run_trial()
    assert (t1.number, t1.prompt, t1.gamma) == (1, None, {"vase": 0.4, "toy": 0.4})

    change = s.prompt("Keep away from the vase.")
    assert change.marker == {"vase": -1, "toy": 0} and change.changed
    t2 = s.run_trial()
    assert t2.gamma == {"vase": 0.2, "toy": 0.4} and t2.prompt == "Keep away from the vase."
    assert t2.episode.min_clearance_by_type()["vase"] > t1.episode.min_clearance_by_type()["vase"]

    data = profile_of(tmp_path)
    assert data["format"] == PROFILE_FORMAT and data["theta"] == {"vase": 0.2, "toy": 0.4}
    start, first = data["history"]
    assert start["kind"] == "start" and start["prompt"] is None and start["trial"]["trial"] == 1
    assert first["prompt"] == "Keep away from the vase." and first["marker"] == {"vase": -1, "toy": 0}
    assert first["gamma_before"] == {"vase": 0.4, "toy": 0.4} and first["gamma_after"] == {"vase": 0.2, "toy": 0.4}
    summary = first["trial"]
    assert summary["environment"] == "A" and summary["steps"] == t2.episode.steps
    assert summary["reached_goal"] is True and summary["softened_steps"] == summary["steps_inside_margin"] == 0
    assert [c["type"] for c in summary["min_clearance"]] == ["vase", "toy"]
    assert summary["min_clearance"][0]["position"] == [-1.0, -3.0]


def test_set_undo_reset_and_their_errors(env_a, tmp_path):
    s = make(env_a, tmp_path)
    s.run_trial()
    with pytest.raises(SessionError, match="nothing to undo"):
        s.undo()
    s.prompt("Keep away from the vase.")
    s.set_gamma("toy", 0.9)
    assert s.theta == {"vase": 0.2, "toy": 0.9}
    for name, value in (("cat", 0.3), ("toy", 0.0), ("toy", 1.5), ("toy", float("nan"))):
        with pytest.raises(SessionError):
            s.set_gamma(name, value)
    assert s.theta == {"vase": 0.2, "toy": 0.9}

    undo = s.undo()
    assert s.theta == {"vase": 0.2, "toy": 0.4} and undo.changed
    s.undo()
    assert s.theta == {"vase": 0.4, "toy": 0.4}
    with pytest.raises(SessionError):
        s.undo()
    s.set_gamma("vase", 0.05)
    s.reset()
    assert s.theta == {"vase": 0.4, "toy": 0.4}
    kinds = [(h["kind"], bool(h.get("undone"))) for h in profile_of(tmp_path)["history"]]
    assert kinds == [("start", False), ("prompt", True), ("set", True), ("undo", False), ("undo", False),
                     ("set", False), ("reset", False)]


def test_switching_environment_keeps_theta_and_adds_missing_types(env_a, tmp_path):
    s = make(env_a, tmp_path)
    s.run_trial()
    s.prompt("Keep away from the vase.")
    s.run_trial()
    change = s.switch("B")
    assert s.env.name == "B" and s.gamma == {"vase": 0.2, "toy": 0.4} and change.notes == ()
    tb = s.run_trial()
    assert tb.number == 1 and tb.environment == "B" and tb.gamma == {"vase": 0.2, "toy": 0.4}

    change = s.switch(str(KITCHEN))
    assert s.gamma == {"cat": 0.4, "glass table": 0.4}
    assert "cat" in change.notes[0] and "glass table" in change.notes[0]
    assert s.theta == {"vase": 0.2, "toy": 0.4, "cat": 0.4, "glass table": 0.4}
    s.prompt("Move closer to the glass table.")
    assert s.theta["glass table"] == pytest.approx(0.6)        # kitchen's d is 1.5 for it
    with pytest.raises(ConfigError):
        s.switch("no-such-environment")
    assert s.env.name == "kitchen"
    s.switch("A")
    assert len(s.current_trials) == 2                          # A's trials are kept
    assert s.gamma == {"vase": 0.2, "toy": 0.4}


def test_pictures_overlay_every_trial_of_the_environment(env_a, tmp_path):
    from PIL import Image

    s = make(env_a, tmp_path, draw=True)
    s.run_trial()
    s.prompt("Keep away from the vase.")
    trial = s.run_trial()
    for key in ("map", "clearance"):
        path = Path(trial.pictures[key])
        assert path.parent == tmp_path / "out" and path.read_bytes()[:4] == b"\x89PNG"
        with Image.open(path) as image:
            assert image.info["Description"] == "trials: 1,2"
    assert profile_of(tmp_path)["history"][-1]["trial"]["pictures"] == trial.pictures
    assert set(trial.seconds) == {"episode", "pictures"}


# ------------------------------------------------------------------ profile


def test_a_profile_is_resumed_with_its_theta_and_history(env_a, tmp_path):
    s = make(env_a, tmp_path)
    s.run_trial()
    s.prompt("Keep away from the vase.")
    s.run_trial()
    again = make(env_a, tmp_path)
    assert again.theta == {"vase": 0.2, "toy": 0.4} and len(again.history) == 2
    assert any("resumed" in n for n in again.notes)
    again.run_trial()
    again.reset()                                   # gamma0 survives the round trip
    assert again.theta == {"vase": 0.4, "toy": 0.4}
    assert len(profile_of(tmp_path)["history"]) == 4


def test_a_profile_for_other_types_is_refused_and_left_alone(env_a, tmp_path):
    path = tmp_path / "out" / "profile.json"
    path.parent.mkdir()
    text = json.dumps({"format": PROFILE_FORMAT, "theta": {"cat": 0.3}, "gamma0": {"cat": 0.4}, "history": []})
    path.write_text(text)
    with pytest.raises(ProfileError, match="cat") as info:
        open_session(env_a, path, interpreter=KeywordInterpreter(env_a.types))
    assert info.value.action == "refuse" and path.read_text() == text
    assert list(path.parent.iterdir()) == [path]


def test_a_profile_sharing_some_types_keeps_the_others(env_a, tmp_path):
    path = tmp_path / "p.json"
    path.write_text(json.dumps({"format": PROFILE_FORMAT, "theta": {"vase": 0.1, "cat": 0.3}, "history": []}))
    s, remarks = open_session(env_a, path, interpreter=KeywordInterpreter(env_a.types))
    assert s.theta == {"vase": 0.1, "cat": 0.3, "toy": 0.4}
    assert any("cat" in r for r in remarks) and any("toy" in r and "gamma0" in r for r in remarks)


def test_a_profile_of_another_format_version_is_refused_untouched(env_a, tmp_path):
    path = tmp_path / "p.json"
    text = json.dumps({"format": PROFILE_FORMAT + 1, "theta": {"vase": 0.2, "toy": 0.4}})
    path.write_text(text)
    with pytest.raises(ProfileError, match=f"format version {PROFILE_FORMAT + 1}") as info:
        open_session(env_a, path, interpreter=KeywordInterpreter(env_a.types))
    assert info.value.action == "refuse" and path.read_text() == text
    assert len(str(info.value).splitlines()) == 1


@pytest.mark.parametrize(
    "content",
    [b"{not json", b"\xff\xfe garbage", b"[1, 2]", b'{"format": 1, "theta": {"vase": 7}}',
     b'{"theta": {"vase": 0.2}}', b'{"format": 1, "theta": {"vase": 0.2}, "history": 3}', b""],
    ids=["syntax", "binary", "list", "gamma-out-of-range", "no-format", "bad-history", "empty"],
)
def test_a_corrupt_profile_is_moved_aside_and_a_fresh_one_started(env_a, tmp_path, content):
    path = tmp_path / "profile.json"
    path.write_bytes(content)
    with pytest.raises(ProfileError) as info:
        read_profile(path)
    assert info.value.action == "backup" and "\n" not in str(info.value)
    s, remarks = open_session(env_a, path, interpreter=KeywordInterpreter(env_a.types))
    backups = list(tmp_path.glob("profile.json.bak-*"))
    assert len(backups) == 1 and backups[0].read_bytes() == content
    assert str(backups[0]) in remarks[0]
    assert s.theta == {"vase": 0.4, "toy": 0.4} and not path.exists()
    s.save()
    assert read_profile(path).theta == {"vase": 0.4, "toy": 0.4}


def test_profile_writes_are_atomic(env_a, tmp_path, monkeypatch):
    s = make(env_a, tmp_path)
    s.run_trial()
    path = tmp_path / "out" / "profile.json"
    before = path.read_bytes()

    def crash(*args):
        raise KeyboardInterrupt           # as if the user pressed Ctrl-C mid-write

    monkeypatch.setattr(files_module.os, "fsync", crash)
    with pytest.raises(KeyboardInterrupt):
        s.prompt("Keep away from the vase.")
    monkeypatch.undo()
    assert path.read_bytes() == before                                  # old profile intact
    assert sorted(p.name for p in path.parent.iterdir()) == ["profile.json"]   # no temporary left
    json.loads(before)

    monkeypatch.setattr(files_module.os, "replace", lambda *a: (_ for _ in ()).throw(OSError(28, "No space")))
    s.set_gamma("toy", 0.5)                      # a failed save keeps the session going (test_hostile_saves)
    monkeypatch.undo()
    assert s.unsaved == "No space" and s.theta["toy"] == 0.5
    assert path.read_bytes() == before
    assert sorted(p.name for p in path.parent.iterdir()) == ["profile.json"]


def test_write_atomic_keeps_permissions_of_an_existing_file(tmp_path):
    path = tmp_path / "f.txt"
    path.write_text("old")
    os.chmod(path, 0o640)
    write_atomic(path, "new")
    assert path.read_text() == "new" and (path.stat().st_mode & 0o777) == 0o640


# ------------------------------------------------------------- prompt files


@pytest.mark.parametrize(
    "content, message",
    [
        (b"", "is empty"),
        (b"\n  \n", "is empty"),
        (b"# only a comment\n\n", "has no prompts"),
        (b"\x89PNG\r\n\x1a\n\x00\x00\x00", "binary"),
        (b"Separate from the vase.\nKeep away from the caf\xe9.\n", "line 2 is not valid UTF-8"),
        (b"Separate from the vase.\nbell \x07 here\n", "line 2: the prompt contains a control character"),
    ],
    ids=["empty", "blank", "comments", "binary", "latin1", "control"],
)
def test_bad_prompt_files_give_one_line(tmp_path, content, message):
    path = tmp_path / "p.txt"
    path.write_bytes(content)
    with pytest.raises(PromptFileError, match=message) as info:
        read_prompt_file(path)
    assert "\n" not in str(info.value) and str(path) in str(info.value)


def test_missing_prompt_file_and_folder(tmp_path):
    with pytest.raises(PromptFileError, match="no such prompt file"):
        read_prompt_file(tmp_path / "missing.txt")
    with pytest.raises(PromptFileError, match="folder"):
        read_prompt_file(tmp_path)


def test_the_paper_prompt_file(tmp_path):
    prompts = [p for _, p in read_prompt_file(ROOT / "prompts" / "paper.txt")]
    assert prompts == ["Separate from the vase.", "You don't have to be so careful about the toy."]
    path = tmp_path / "p.txt"
    path.write_text("\ufeff# header\n\n  Separate from the vase.  \n# skipped\nSecond.\n", encoding="utf-8")
    assert read_prompt_file(path) == [(3, "Separate from the vase."), (5, "Second.")]


def test_empty_prompt_is_a_prompt_error(env_a, tmp_path):
    s = make(env_a, tmp_path)
    with pytest.raises(PromptError):
        s.prompt("   ")
    assert s.history == []


def test_markdown_report_lists_every_trial_and_notes_unchanged_theta(env_a, tmp_path):
    s = make(env_a, tmp_path)
    s.run_trial()
    s.prompt("Keep away from the vase.")
    s.run_trial()
    s.prompt("Nice weather | today.")
    s.run_trial()
    pictures = {"map": str(tmp_path / "map-A.png"), "clearance": str(tmp_path / "clearance-A.png")}
    text = markdown_report([(env_a, s.current_trials, pictures)], tmp_path, "p.txt", "From gamma0.")
    rows = [line for line in text.splitlines() if line.startswith("| ") and not line.startswith("| trial")]
    assert len(rows) == 3
    assert "vase -1, toy 0" in rows[1] and "vase=0.2, toy=0.4" in rows[1]
    assert "(unchanged)" in rows[2] and "Nice weather \\| today." in rows[2]
    assert "![map A](map-A.png)" in text and "![clearance A](clearance-A.png)" in text
