"""Hostile battery: two sessions on one profile lose nothing.

A profile has one writer: a second chat on a profile in use is refused at once
with a message naming the first (its command and process id), before it loads
anything; the lock dies with its process, however it ends.
"""

from __future__ import annotations

import fcntl
import json
import os
import signal
import subprocess
import sys
import time

import pytest

from chatmpc_cli.profile import ProfileError, ProfileLock
from conftest import this_checkout
from hostile import explain, invoke


def test_a_second_lock_on_a_profile_is_refused_naming_the_first(tmp_path):
    path = tmp_path / "p.json"
    link = tmp_path / "link.json"
    link.symlink_to(path)
    with ProfileLock(path, "chatmpc chat"):
        for other in (path, link):                                    # a symlink shares its target's lock
            with pytest.raises(ProfileError) as info:
                ProfileLock(other, "chatmpc chat").acquire()
            assert f"is in use by chatmpc chat (pid {os.getpid()})" in str(info.value)
            assert info.value.action == "refuse"
    assert not list(tmp_path.glob(".*.lock"))                          # released and removed
    with ProfileLock(link, "again"):
        pass


def test_the_lock_dies_with_its_process(tmp_path):
    path = tmp_path / "p.json"
    code = ("import sys, time; from chatmpc_cli.profile import ProfileLock; "
            "ProfileLock(sys.argv[1], 'holder').acquire(); print('held', flush=True); time.sleep(60)")
    child = subprocess.Popen([sys.executable, "-c", code, str(path)], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "held"
    with pytest.raises(ProfileError, match=f"in use by holder \\(pid {child.pid}\\)"):
        ProfileLock(path).acquire()
    child.send_signal(signal.SIGKILL)
    child.wait(10)
    child.stdout.close()
    with ProfileLock(path, "next"):                                    # at once, nothing to clean by hand
        pass


def _held(lock_file) -> bool:
    try:
        fd = os.open(lock_file, os.O_RDONLY)
    except FileNotFoundError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)
    return False


@pytest.mark.slow
def test_two_chats_on_one_profile_lose_nothing(tmp_path):
    """The first chat is a process of its own; the others run here, one after the other."""
    profile = tmp_path / "s.json"
    first = subprocess.Popen([sys.executable, "-m", "chatmpc_cli", "chat", "--env", "A", "--profile", str(profile),
                              "--out", str(tmp_path / "one")], env=this_checkout(), stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not _held(tmp_path / ".s.json.lock") and time.monotonic() < deadline:
        time.sleep(0.05)
    args = ["chat", "--env", "A", "--profile", profile, "--out", tmp_path / "two"]
    outcome, second = invoke("two chats on one profile", *args, input="Keep away from the toy.\n/quit\n")
    assert outcome == "error" and second.exit_code == 2, explain(outcome, second)
    assert f"profile {profile} is in use by chatmpc chat (pid {first.pid})" in second.stderr
    assert "Trial" not in second.output                                 # refused before anything ran

    out, err = first.communicate("Separate from the vase.\n/quit\n", timeout=240)
    assert first.returncode == 0 and "quit: profile saved" in out, err
    outcome, third = invoke("two chats on one profile", *args, input="Keep away from the toy.\n/quit\n")
    assert outcome == "accepted" and "resumed profile" in third.output, explain(outcome, third)

    prompts = [e.get("prompt") for e in json.loads(profile.read_text())["history"]]
    assert prompts == [None, "Separate from the vase.", None, "Keep away from the toy."]   # both sessions' work
    assert not list(tmp_path.glob(".*.lock"))
