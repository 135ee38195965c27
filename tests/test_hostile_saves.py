"""Hostile battery: saves that fail (disk full, read-only folder) lose nothing.

A failed save leaves the previous profile as it was, keeps the session going,
says so once, and keeps the change for the next save, which writes it.
"""

from __future__ import annotations

import errno
import json
import os

import pytest

from chatmpc_cli import files as files_module
from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.profile import read_profile
from chatmpc_cli.session import Session
from hostile import explain, folder_made_read_only, invoke, record

ENV_A = load_environment("A")


def _disk_full_for(monkeypatch, names: tuple[str, ...], failing):
    """fsync fails with ENOSPC for files whose name holds one of ``names`` while ``failing()``."""
    real = os.fsync

    def fsync(fd):
        target = os.readlink(f"/proc/self/fd/{fd}")
        if failing() and any(n in os.path.basename(target) for n in names):
            raise OSError(errno.ENOSPC, "No space left on device")
        return real(fd)

    monkeypatch.setattr(files_module.os, "fsync", fsync)


def _check_recovers(s: Session, path, before: bytes, unsaved_changes: int) -> None:
    assert path.read_bytes() == before                                    # the previous profile, untouched
    assert not [p for p in path.parent.iterdir() if p.name.endswith(".tmp")]
    assert s.unsaved and len([w for w in s.warnings if "not saved" in w]) == 1
    assert len(s.history) == len(read_profile(path).history) + unsaved_changes


def test_a_disk_full_save_keeps_the_old_profile_and_the_next_save_writes_everything(tmp_path, monkeypatch):
    path = tmp_path / "profile.json"
    s = Session(ENV_A, out=tmp_path, profile=path, draw=False)
    s.run_trial()
    before, full = path.read_bytes(), [True]
    _disk_full_for(monkeypatch, ("profile.json",), lambda: full[0])
    s.set_gamma("vase", 0.3)
    s.run_trial()
    s.set_gamma("toy", 0.5)                                               # a second change while the disk is full
    _check_recovers(s, path, before, unsaved_changes=2)
    assert s.warnings[0].startswith(f"profile {path} not saved (No space left on device)")
    full[0] = False
    s.set_gamma("vase", 0.25)
    assert s.unsaved is None and "saved again" in s.warnings[-1]
    profile = read_profile(path)
    assert profile.theta == {"vase": 0.25, "toy": 0.5} and len(profile.history) == len(s.history) == 4
    assert profile.history[1].trial["gamma"] == {"vase": 0.3, "toy": 0.4}   # the trial run while full is kept
    record("saves: disk full (ENOSPC)", "accepted")


def test_a_read_only_folder_keeps_the_old_profile_and_the_next_save_writes_everything(tmp_path):
    with folder_made_read_only(tmp_path / "ro") as switch:
        path = tmp_path / "ro" / "profile.json"
        s = Session(ENV_A, out=tmp_path / "ro", profile=path, draw=False)
        s.run_trial()
        before = path.read_bytes()
        switch.read_only()
        s.set_gamma("vase", 0.3)
        s.run_trial()
        assert s.unsaved in ("Read-only file system", "Permission denied")
        _check_recovers(s, path, before, unsaved_changes=1)
        switch.writable()
        s.save()
        assert read_profile(path).theta["vase"] == 0.3 and len(read_profile(path).history) == 2
    record("saves: read-only folder", "accepted")


def test_pictures_that_cannot_be_written_keep_the_trial(tmp_path, monkeypatch):
    from chatmpc_cli import render, render_clearance

    s = Session(ENV_A, out=tmp_path, profile=tmp_path / "profile.json")
    # render_clearance holds render.save by name: a patch of render alone would stay in it for good
    monkeypatch.setattr(render, "save", _full_png)
    monkeypatch.setattr(render_clearance, "save", _full_png)
    trial = s.run_trial()
    assert trial.pictures == {} and any("pictures not written" in w for w in s.warnings)
    assert read_profile(tmp_path / "profile.json").history[0].trial["steps"] == trial.episode.steps
    record("saves: pictures on a full disk", "accepted")


def _full_png(fig, path, drawings):
    raise OSError(errno.ENOSPC, "No space left on device")


@pytest.mark.slow
def test_a_chat_on_a_full_disk_goes_on_says_so_once_and_saves_when_it_can(tmp_path, monkeypatch):
    saves = [0]
    real = os.fsync

    def fsync(fd):                                   # profile saves 3 to 6 hit a full disk, then space is back
        if ".profile.json." in os.readlink(f"/proc/self/fd/{fd}"):
            saves[0] += 1
            if 3 <= saves[0] <= 6:
                raise OSError(errno.ENOSPC, "No space left on device")
        return real(fd)

    monkeypatch.setattr(files_module.os, "fsync", fsync)
    out = tmp_path / "o"
    outcome, result = invoke("saves: chat on a full disk", "chat", "--env", "A", "--out", out,
                             input="/set vase=0.3\nSeparate from the vase.\n/set toy=0.6\n/quit\n")
    assert outcome == "accepted", explain(outcome, result)
    text = " ".join(result.output.split())
    assert text.count("not saved (No space left on device); the change is kept") == 1
    assert text.count("saved again, with the changes not saved before") == 1
    assert "Trial 3 goal in" in text and "quit: profile saved" in text
    data = json.loads((out / "profile.json").read_text())
    assert [e["kind"] for e in data["history"]] == ["start", "set", "prompt", "set"]
    assert data["theta"] == {"vase": 0.15, "toy": 0.6}


@pytest.mark.slow
def test_a_chat_whose_last_save_fails_says_theta_in_its_error(tmp_path, monkeypatch):
    out = tmp_path / "o"
    calls = [0]
    real = os.fsync

    def fsync(fd):
        if ".profile.json." in os.readlink(f"/proc/self/fd/{fd}"):
            calls[0] += 1
            if calls[0] > 4:
                raise OSError(errno.ENOSPC, "No space left on device")
        return real(fd)

    monkeypatch.setattr(files_module.os, "fsync", fsync)
    outcome, result = invoke("saves: chat, last save fails", "chat", "--env", "A", "--out", out,
                             input="/set vase=0.3\n/set toy=0.7\n")
    assert outcome == "error" and result.exit_code == 1, explain(outcome, result)
    assert "error: profile" in result.stderr and "θ was vase=0.3 toy=0.7" in " ".join(result.stderr.split())
