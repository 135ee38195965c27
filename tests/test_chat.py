"""`chatmpc chat` end to end with the real sentence model: through piped standard
input and through a pseudo-terminal (line editing with prompt_toolkit, Ctrl-C, the preview)."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import time

import pytest

from conftest import chatmpc, this_checkout

pexpect = pytest.importorskip("pexpect")

PAPER = ["Separate from the vase.", "You don't have to be so careful about the toy."]
PNG = b"\x89PNG\r\n\x1a\n"
BRAILLE = re.compile("[\u2801-\u28ff]")


ESC = r"(?:\x1b\[[0-9;?]*[A-Za-z])*"


def loose(text: str) -> str:
    """A pattern for ``text`` as a terminal shows it: styles (escape sequences) anywhere between characters."""
    return ESC.join(re.escape(c) for c in text)


def load(path):
    return json.loads(path.read_text(encoding="utf-8"))


def trials_drawn(path) -> str:
    """Which trials a picture shows (the PNG says so in its description)."""
    from PIL import Image

    with Image.open(path) as image:
        return image.info.get("Description", "")


def session_folders(out):
    return sorted(p for p in out.iterdir() if p.is_dir() and p.name.startswith("chat-"))


def check_paper_session(out):
    """The profile after: the two paper prompts, /undo, /env B, /quit; and the pictures of every trial."""
    data = load(out / "profile.json")
    assert data["format"] == 1
    assert data["theta"] == {"vase": 0.2, "toy": 0.4}            # the toy prompt was undone
    h = data["history"]
    assert [e["kind"] for e in h[:5]] == ["start", "prompt", "prompt", "undo", "env"]
    start, vase, toy, undo, env = h[:5]
    assert start["trial"]["gamma"] == {"vase": 0.4, "toy": 0.4}
    assert vase["prompt"] == PAPER[0] and vase["marker"] == {"vase": -1, "toy": 0}
    assert vase["gamma_before"] == {"vase": 0.4, "toy": 0.4} and vase["gamma_after"] == {"vase": 0.2, "toy": 0.4}
    assert toy["prompt"] == PAPER[1] and toy["marker"] == {"vase": 0, "toy": 1}
    assert toy["gamma_after"] == {"vase": 0.2, "toy": 0.8} and toy["undone"] is True
    assert undo["gamma_after"] == {"vase": 0.2, "toy": 0.4} and undo["undoes"] == toy["index"]
    assert env["environment"] == "B" and env["trial"]["environment"] == "B"
    assert env["trial"]["trial"] == 1 and env["trial"]["gamma"] == {"vase": 0.2, "toy": 0.4}
    # vase clearance grew from trial 1 to 2, toy clearance shrank from 2 to 3
    v1, v2 = (e["trial"]["min_clearance_by_type"]["vase"] for e in (start, vase))
    t2, t3 = (e["trial"]["min_clearance_by_type"]["toy"] for e in (vase, toy))
    assert v2 > v1 and t3 < t2
    assert [e["trial"]["trial"] for e in (start, vase, toy, undo)] == [1, 2, 3, 4]
    (folder,) = session_folders(out)                           # this session's pictures, apart
    for e in h[:5]:
        assert e["trial"]["reached_goal"] is True
        for path in e["trial"]["pictures"].values():
            assert os.path.dirname(path) == str(folder)
    # written at exit, each showing every trial of its environment
    for name, trials in (("map-A.png", "1,2,3,4"), ("clearance-A.png", "1,2,3,4"), ("map-B.png", "1"),
                         ("clearance-B.png", "1")):
        assert (folder / name).read_bytes()[:8] == PNG
        assert trials_drawn(folder / name) == f"trials: {trials}", name
    return data


@pytest.mark.slow
def test_chat_through_piped_input(tmp_path):
    out = tmp_path / "out"
    lines = [
        PAPER[0], "", PAPER[1], "/gamma", "/history", "/undo", "/history",
        # bad input: each gets a message and the session goes on
        "/frobnicate", "/set glass table=0.3", "/set vase=1.5", "/set vase=0", "/set vase", "",
        "   ", "/env no-such-place", "/env",
        "/env B", "/help", "/save", "/quit", "Never read: after /quit.",
    ]
    stdin = "\n".join(lines).encode() + b"\n"
    stdin = stdin.replace(b"/help\n", b"/help\n\xff\xfe not utf-8\n")
    result = subprocess.run([sys.executable, "-m", "chatmpc_cli", "chat", "--env", "A", "--out", str(out)],
                            cwd=tmp_path, env=this_checkout(), input=stdin, capture_output=True, timeout=300)
    text, err = result.stdout.decode(), result.stderr.decode()
    assert result.returncode == 0, err
    assert "Trial 1 in A (no prompt)" in text
    assert "Trial 2  goal in 23 steps" in text and "Trial 3  goal in 23 steps" in text
    assert "marker vase −1  toy 0" in text and "marker vase 0  toy +1" in text
    assert "θ vase 0.4 → 0.2  toy 0.4" in text and "θ vase 0.2  toy 0.4 → 0.8" in text
    assert "min clearance vase 0.915 → 1.265, toy 0.915 → 0.567 m" in text     # what changed in the route
    assert "θ in A: vase=0.2  toy=0.8" in text                       # /gamma before /undo
    # /history and /undo speak in trials and prompts
    assert "Trial 2   “Separate from the vase.”" in text
    assert "undid “You don't have to be so careful about the toy.” (the prompt before Trial 3)" in text
    notes = [h.get("note") for h in json.loads((out / "profile.json").read_text())["history"] if h["kind"] == "undo"]
    assert notes == ["undid “You don't have to be so careful about the toy.” (the prompt before Trial 3)"]  # as said
    assert "“You don't have to be so careful about the toy.”  (undone)" in text
    assert "entry" not in text
    # the pictures' folder is named once, relative to where the chat runs; no preview in a pipe
    assert text.count("pictures in out/chat-") == 2 and "(now)" not in text and not BRAILLE.search(text)
    assert "unknown command /frobnicate" in text
    assert "no obstacle of type 'glass table'" in text
    assert "gamma for vase must lie in [0.01, 1] (above 1 the barrier no longer keeps h >= 0); got 1.5" in text
    assert "usage: /set TYPE=VALUE" in text
    assert "empty" not in text and text.count("\n! ") == text.count("! ")       # empty lines do nothing
    assert "no-such-place: no such environment file" in text and "staying in environment A" in text
    assert "usage: /env NAME" in text
    assert "not UTF-8" in text
    assert "Trial 1 in B" in text and "/history" in text[text.find("Commands:"):]
    assert "profile saved" in text and "Traceback" not in err + text
    assert "Never read" not in text.split("/quit")[-1]
    data = check_paper_session(out)
    assert len(data["history"]) == 5                     # bad lines changed nothing


def spawn(*args, cwd, columns=120):
    env = {**this_checkout(), "PROMPT_TOOLKIT_NO_CPR": "1", "COLUMNS": str(columns), "TERM": "xterm"}
    return pexpect.spawn(sys.executable, ["-m", "chatmpc_cli", *map(str, args)], cwd=str(cwd), env=env,
                         encoding="utf-8", timeout=180, dimensions=(50, columns))


@pytest.mark.slow
def test_chat_through_a_terminal_then_resume_and_leave_with_ctrl_c(tmp_path):
    out = tmp_path / "out"
    child = spawn("chat", "--env", "A", "--out", out, cwd=tmp_path)
    child.expect("Trial 1 in A")
    child.expect(loose("Trial 1 (now)"))                       # the preview of Trial 1
    child.expect("chatmpc>")
    for line, expected in [(PAPER[0], "Trial 2  goal"), (PAPER[1], "Trial 3  goal"), ("/undo", "Trial 4  goal"),
                           ("/env B", "Trial 1  goal")]:
        child.sendline(line)
        child.expect(loose(expected))
        child.expect("chatmpc>")
    child.sendline("/quit")
    child.expect("profile saved")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0
    check_paper_session(out)
    history = (out / "chat-history.txt").read_text()
    assert PAPER[0] in history and "/env B" in history            # typed lines are remembered

    # a second session resumes the profile's theta, in a folder of its own
    child = spawn("chat", "--env", "B", "--out", out, cwd=tmp_path)
    child.expect(loose("resumed profile"))
    child.expect("Trial 1 in B")
    child.expect("chatmpc>")
    child.sendline("/gamma")
    child.expect(loose("vase=0.2  toy=0.4"))
    child.expect("chatmpc>")
    # Ctrl-C clears the line being typed: the half line is gone, the chat goes on
    child.send("Keep away from the vase and")
    time.sleep(0.3)
    child.sendcontrol("c")
    child.expect(loose("line cleared; Ctrl-C again or Ctrl-D to leave"))
    child.expect("chatmpc>")
    child.sendline("Keep away from the toy.")
    child.expect(loose("marker vase 0  toy −1"))
    child.expect(loose("Trial 2  goal"))
    child.expect(loose("Trial 2 (now)"))
    child.expect("chatmpc>")
    # Ctrl-C twice leaves, saving the profile
    child.sendcontrol("c")
    child.expect(loose("line cleared"))
    child.expect("chatmpc>")
    child.sendcontrol("c")
    child.expect(loose("interrupted: profile saved"))
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0
    data = load(out / "profile.json")
    assert data["theta"] == {"vase": 0.2, "toy": 0.2}
    assert len(data["history"]) == 7 and data["history"][5]["kind"] == "start"
    assert data["history"][6]["prompt"] == "Keep away from the toy."
    first, second = session_folders(out)
    assert trials_drawn(second / "map-B.png") == "trials: 1,2" and trials_drawn(first / "map-B.png") == "trials: 1"


@pytest.mark.slow
def test_no_preview_and_ctrl_d_leaves(tmp_path):
    child = spawn("chat", "--env", "B", "--no-preview", "--out", tmp_path / "out", cwd=tmp_path, columns=80)
    child.expect("Trial 1 in B")
    child.expect("chatmpc>")
    assert "(now)" not in child.before and not BRAILLE.search(child.before)
    child.sendline("/set VASE=0.2")                       # type names in any case
    child.expect(loose("θ vase 0.4 → 0.2  toy 0.4"))
    child.expect(loose("Trial 2  goal"))
    child.expect("chatmpc>")
    assert "(now)" not in child.before and not BRAILLE.search(child.before)
    child.sendeof()
    child.expect(loose("end of input: profile saved"))
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0


@pytest.mark.slow
def test_a_corrupt_profile_is_backed_up_and_a_fresh_one_started(tmp_path):
    profile = tmp_path / "me.json"
    profile.write_text('{"format": 1, "theta": {"vase": 0.2,', encoding="utf-8")
    result = chatmpc("chat", "--env", "A", "--profile", profile, "--out", tmp_path / "o", cwd=tmp_path,
                     input="/gamma\n")                     # then end of input, like Ctrl-D
    assert result.returncode == 0, result.stderr
    backups = list(tmp_path.glob("me.json.bak-*"))
    assert len(backups) == 1 and backups[0].read_text() == '{"format": 1, "theta": {"vase": 0.2,'
    assert "not valid JSON" in result.stdout and str(backups[0].name) in result.stdout
    assert "θ in A: vase=0.4  toy=0.4" in result.stdout
    assert "end of input: profile saved" in result.stdout
    assert load(profile)["history"][0]["kind"] == "start"


@pytest.mark.slow
def test_a_model_name_that_cannot_be_loaded_ends_the_chat_at_the_first_sentence(tmp_path):
    result = chatmpc("chat", "--model", "no-such-model", "--out", tmp_path / "o", cwd=tmp_path,
                     input="Separate from the vase.\n/quit\n")
    assert result.returncode == 2 and "Traceback" not in result.stderr + result.stdout
    assert "Trial 1 in A" in result.stdout and "profile saved" in result.stdout     # Trial 1 ran, nothing lost
    assert "no-such-model: no such model folder" in result.stderr and "hub" not in result.stderr.lower()


def test_a_model_folder_that_is_no_model_is_refused_before_any_work(tmp_path):
    result = chatmpc("chat", "--model", tmp_path, "--out", tmp_path / "o", cwd=tmp_path, input="")
    assert result.returncode == 2 and "not a SentenceTransformer model folder" in result.stderr
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize(
    "content, message",
    [
        ({"format": 99, "theta": {"vase": 0.2, "toy": 0.4}}, "format version 99"),
        ({"format": 1, "theta": {"cat": 0.2}}, "for obstacle types cat"),
    ],
    ids=["other-version", "other-types"],
)
def test_a_profile_that_cannot_be_used_is_refused_and_kept(tmp_path, content, message):
    profile = tmp_path / "profile.json"
    profile.write_text(json.dumps(content))
    before = profile.read_bytes()
    result = chatmpc("chat", "--env", "A", "--profile", profile, "--out", tmp_path / "o", cwd=tmp_path, input="")
    assert result.returncode == 2
    assert message in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert "Traceback" not in result.stderr
    assert profile.read_bytes() == before and sorted(p.name for p in tmp_path.iterdir()) == ["profile.json"]


def test_chat_with_an_environment_that_cannot_be_loaded(tmp_path):
    result = chatmpc("chat", "--env", "nowhere", "--out", tmp_path / "o", cwd=tmp_path, input="")
    assert result.returncode == 2 and "nowhere: no such environment file" in result.stderr
    assert not (tmp_path / "o").exists()


def test_chat_with_an_output_folder_that_is_a_file(tmp_path):
    blocker = tmp_path / "out"
    blocker.write_text("a file")
    result = chatmpc("chat", "--env", "A", "--out", blocker, cwd=tmp_path, input="/quit\n")
    assert result.returncode == 2 and "exists and is a regular file, not a folder" in result.stderr
    assert blocker.read_text() == "a file"


def test_a_command_that_takes_nothing_refuses_an_argument_and_does_nothing():
    """'/reset vase' would reset every type and '/undo 3' undo one change: both are refused, as in replay."""
    from rich.console import Console

    from chatmpc_cli.chat import Chat
    from chatmpc_cli.environment_file import load_environment
    from chatmpc_cli.session import Session

    console = Console(record=True, width=200)
    session = Session(load_environment("A"), draw=False)
    talk = Chat(session, console)
    talk.trial()
    talk.command("/set vase=0.3")
    for line in ("/reset vase", "/undo 3", "/history 5", "/save now"):
        assert talk.command(line) is True
    assert talk.command("/quit now") is True                 # not left
    text = console.export_text()
    for name in ("reset", "undo", "history", "save", "quit"):
        assert f"/{name} takes nothing after it; nothing was done" in text
    assert session.gamma == {"vase": 0.3, "toy": 0.4} and len(session.current_trials) == 2
    assert talk.command("/quit") is False
