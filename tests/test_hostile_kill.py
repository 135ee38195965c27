"""Hostile battery: kill -9 in the middle of saving a profile, many times.

After every kill the profile is the old one or the new one (valid JSON, a whole
history with theta as it was written, never shorter than before), the lock died
with the process, and the temporary file a kill may leave is cleaned by the next
start.
"""

from __future__ import annotations

import random
import signal
import subprocess
import sys
import time

import pytest

from chatmpc_cli.profile import ProfileLock, read_profile
from conftest import this_checkout
from hostile import explain, invoke, record

SAVER = """
import sys
from pathlib import Path
from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.files import clean_stale_temps
from chatmpc_cli.profile import ProfileLock
from chatmpc_cli.session import Session

path = Path(sys.argv[1])
cleaned = clean_stale_temps(path.parent)
lock = ProfileLock(path, "kill test").acquire()
session = Session(load_environment("A"), out=path.parent, profile=path, draw=False)
print("ready", len(session.history), len(cleaned), flush=True)
k = 0
while True:                       # one profile save per change, back to back
    k += 1
    session.set_gamma("vase", round(0.2 + 0.01 * (k % 50), 2))
"""


def _check(path, at_least: int) -> int:
    profile = read_profile(path)                                   # valid JSON and a valid profile
    history = profile.history
    assert [h.index for h in history] == list(range(1, len(history) + 1))
    assert len(history) >= at_least                                  # never an older state than before
    if history:
        assert profile.theta == history[-1].gamma_after               # theta and history written together
    return len(history)


@pytest.mark.slow
def test_kill_9_during_profile_saves_leaves_the_old_or_the_new_profile(tmp_path):
    path = tmp_path / "profile.json"
    rng = random.Random(12)
    kills, leftovers, cleaned, entries = 40, 0, 0, 0
    for _ in range(kills):
        child = subprocess.Popen([sys.executable, "-c", SAVER, str(path)], stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, text=True)
        ready = child.stdout.readline().split()
        assert ready and ready[0] == "ready", child.stderr.read()   # the lock died with the last one
        assert int(ready[1]) == entries
        cleaned += int(ready[2])
        while _saved(path) <= entries:                                 # its first save is done: now kill it
            time.sleep(0.002)
        time.sleep(rng.uniform(0.0, 0.12))
        child.send_signal(signal.SIGKILL)
        child.wait(10)
        child.stdout.close()
        child.stderr.close()
        entries = _check(path, entries)
        leftovers += len(list(tmp_path.glob(".profile.json.*.tmp")))
        record("kill -9 mid-save", "accepted")
    assert entries > kills                                            # the saver got far each time
    cleaned += clean_start(path)                                      # as the next start would, after the last kill
    assert cleaned == leftovers and not list(tmp_path.glob(".*.tmp"))  # every temporary left was cleaned
    print(f"{kills} kills: {entries} saves survived, {leftovers} temporary files left by kills, all cleaned")


def _saved(path) -> int:
    try:
        return len(read_profile(path).history)
    except Exception:
        return -1


def clean_start(path) -> int:
    from chatmpc_cli.files import clean_stale_temps

    return len(clean_stale_temps(path.parent))


@pytest.mark.slow
def test_kill_9_of_a_real_chat_mid_session_then_a_clean_restart(tmp_path):
    out = tmp_path / "o"
    lines = "".join(f"/set vase={0.2 + 0.05 * (k % 6):.2f}\n" for k in range(200))
    child = subprocess.Popen([sys.executable, "-m", "chatmpc_cli", "chat", "--env", "A", "--out", str(out)],
                             env=this_checkout(), stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, text=True)
    child.stdin.write(lines)
    child.stdin.flush()
    profile = out / "profile.json"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not profile.exists() or profile.stat().st_size < 5000):
        time.sleep(0.05)
    time.sleep(random.Random(3).uniform(0.1, 0.6))
    child.send_signal(signal.SIGKILL)
    child.wait(10)
    entries = _check(profile, 3)
    with ProfileLock(profile, "test"):                               # the lock died with the chat
        pass
    outcome, result = invoke("kill -9 of a chat, then restart", "chat", "--env", "A", "--out", out, input="/quit\n")
    assert outcome == "accepted" and "resumed profile" in result.output, explain(outcome, result)
    assert _check(profile, entries + 1) == entries + 1                # resumed and added its Trial 1
    assert not list(out.glob("*.tmp")) and not list(out.glob(".*.tmp")) and not list(out.glob(".*.lock"))
