"""Nothing outlives a chat: its picture worker ends with it on /quit, SIGTERM, SIGHUP and kill -9,
through a terminal and through a pipe; a signal that lets the chat finish saves the profile and
writes the last pictures."""

from __future__ import annotations

import glob
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import this_checkout

pexpect = pytest.importorskip("pexpect")
pytestmark = pytest.mark.skipif(not Path("/proc/self/environ").exists(), reason="reads the process table in /proc")

WAIT = 45.0          # seconds: the longest a worker may take to leave after its chat (watchdog 10 s + a drawing)


def helpers_of(chat_pid: int) -> list[int]:
    """Processes started for this chat: the picture worker carries the chat's pid in its environment."""
    mark = f"CHATMPC_PARENT_PID={chat_pid}".encode()
    found = []
    for folder in glob.glob("/proc/[0-9]*"):
        try:
            with open(f"{folder}/environ", "rb") as f:
                if mark in f.read().split(b"\0"):
                    found.append(int(folder.rsplit("/", 1)[1]))
        except OSError:
            continue
    return found


def children_of(pid: int) -> list[int]:
    out = []
    for folder in glob.glob("/proc/[0-9]*"):
        try:
            with open(f"{folder}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(folder.rsplit("/", 1)[1]))
    return out


def wait_until(condition, timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.1)
    return condition()


def described(path) -> str:
    from PIL import Image

    with Image.open(path) as image:
        return image.info.get("Description", "")


def start_in_terminal(out: Path):
    env = {**this_checkout(), "PROMPT_TOOLKIT_NO_CPR": "1", "TERM": "xterm", "COLUMNS": "100"}
    child = pexpect.spawn(sys.executable, ["-m", "chatmpc_cli", "chat", "--env", "A", "--out", str(out)],
                          cwd=str(out.parent), env=env, encoding="utf-8", timeout=180, dimensions=(50, 100))
    child.expect("chatmpc>")
    child.sendline("/set vase=0.2")
    child.expect("Trial 2")
    child.expect("chatmpc>")
    return child


def check_after(chat_pid: int, out: Path, finished: bool) -> None:
    assert wait_until(lambda: not helpers_of(chat_pid), WAIT), f"still running: {helpers_of(chat_pid)}"
    (folder,) = [p for p in out.glob("chat-*") if p.is_dir()]
    assert not list(folder.glob(".*.tmp"))
    # even after kill -9 the worker finishes what it was given before it leaves
    assert described(folder / "map-A.png") == "trials: 1,2"
    if finished:
        history = json.loads((out / "profile.json").read_text())["history"]
        assert history[-1]["kind"] == "set" and history[-1]["trial"]["trial"] == 2


@pytest.mark.slow
@pytest.mark.parametrize("name", ["SIGTERM", "SIGHUP", "SIGKILL", "SIGTERM", "SIGKILL"])
def test_a_chat_on_a_terminal_leaves_nothing_running_whatever_ends_it(tmp_path, name):
    number = getattr(signal, name)
    out = tmp_path / "out"
    child = start_in_terminal(out)
    assert wait_until(lambda: helpers_of(child.pid), 30)
    workers = helpers_of(child.pid)
    assert set(workers) <= set(children_of(child.pid))            # started by the chat, nothing else
    os.kill(child.pid, number)
    child.expect(pexpect.EOF, timeout=120)
    child.close()
    if number == signal.SIGKILL:
        assert child.signalstatus == signal.SIGKILL
    else:
        assert child.exitstatus == 128 + number                   # it finished as on /quit
        assert ("terminated" if name == "SIGTERM" else "hung up") + ": profile saved" in child.before
    check_after(child.pid, out, finished=number != signal.SIGKILL)


@pytest.mark.slow
@pytest.mark.parametrize("delay", [0.0, 0.02, 0.05, 0.1])
def test_a_signal_while_keys_arrive_still_ends_the_chat(tmp_path, delay):
    """SIGTERM while the line editor is busy with typed keys: the chat leaves as on /quit
    (raised inside one of the event loop's callbacks, it used to stop at "Press ENTER to continue")."""
    out = tmp_path / "out"
    env = {**this_checkout(), "PROMPT_TOOLKIT_NO_CPR": "1", "TERM": "xterm"}
    child = pexpect.spawn(sys.executable, ["-m", "chatmpc_cli", "chat", "--env", "A", "--out", str(out)],
                          cwd=str(tmp_path), env=env, encoding="utf-8", timeout=120, dimensions=(50, 100))
    child.expect("chatmpc>")
    child.send("keep away from the vase please " * 20)
    time.sleep(delay)
    os.kill(child.pid, signal.SIGTERM)
    child.expect(pexpect.EOF, timeout=60)
    child.close()
    assert child.exitstatus == 128 + signal.SIGTERM
    assert "Press ENTER" not in child.before
    assert "terminated: profile saved" in child.before


@pytest.mark.parametrize("name", ["SIGKILL", "SIGTERM", "quit"])
def test_a_chat_on_a_pipe_leaves_nothing_running(tmp_path, name):
    out = tmp_path / "out"
    chat = subprocess.Popen([sys.executable, "-m", "chatmpc_cli", "chat", "--env", "A", "--out", str(out)],
                            cwd=tmp_path, env=this_checkout(), stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        chat.stdin.write("/set vase=0.2\n")
        chat.stdin.flush()
        seen = ""
        while "Trial 2" not in seen:
            line = chat.stdout.readline()
            assert line, chat.stderr.read()
            seen += line
        assert wait_until(lambda: helpers_of(chat.pid), 30)
        if name == "quit":
            chat.stdin.write("/quit\n")
            chat.stdin.flush()
        else:
            os.kill(chat.pid, getattr(signal, name))
        chat.wait(120)
    finally:
        if chat.poll() is None:
            chat.kill()
    check_after(chat.pid, out, finished=name != "SIGKILL")
