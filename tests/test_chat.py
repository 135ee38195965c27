"""`chatmpc chat` end to end with the real sentence model: through piped standard
input and through a pseudo-terminal (line editing with prompt_toolkit)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from conftest import chatmpc

pexpect = pytest.importorskip("pexpect")

PAPER = ["Separate from the vase.", "You don't have to be so careful about the toy."]
PNG = b"\x89PNG\r\n\x1a\n"


def load(path):
    return json.loads(path.read_text(encoding="utf-8"))


def check_paper_session(out):
    """The profile after: the two paper prompts, /undo, /env B, /quit."""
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
    for e in h[:5]:
        assert e["trial"]["reached_goal"] is True
        for path in e["trial"]["pictures"].values():
            assert (out / os.path.basename(path)).read_bytes()[:8] == PNG
    for name in ("map-A.png", "clearance-A.png", "map-B.png", "clearance-B.png"):
        assert (out / name).read_bytes()[:8] == PNG
    return data


@pytest.mark.slow
def test_chat_through_piped_input(tmp_path):
    out = tmp_path / "out"
    lines = [
        PAPER[0], PAPER[1], "/gamma", "/undo",
        # bad input: each gets a message and the session goes on
        "/frobnicate", "/set glass table=0.3", "/set vase=1.5", "/set vase=0", "/set vase", "",
        "   ", "/env no-such-place", "/env",
        "/env B", "/help", "/save", "/quit", "Never read: after /quit.",
    ]
    stdin = "\n".join(lines).encode() + b"\n"
    stdin = stdin.replace(b"/help\n", b"/help\n\xff\xfe not utf-8\n")
    result = subprocess.run([sys.executable, "-m", "chatmpc_cli", "chat", "--env", "A", "--out", str(out)],
                            cwd=tmp_path, input=stdin, capture_output=True, timeout=300)
    text, err = result.stdout.decode(), result.stderr.decode()
    assert result.returncode == 0, err
    assert "Trial 1 in A" in text and "Trial 2 in A" in text and "Trial 3 in A" in text
    assert "marker: vase −1  toy 0" in text and "marker: vase 0  toy +1" in text
    assert "θ in A: vase=0.2  toy=0.8" in text                       # /gamma before /undo
    assert "unknown command /frobnicate" in text
    assert "no obstacle of type 'glass table'" in text
    assert "gamma for vase must lie in [0.01, 1] (above 1 the barrier no longer keeps h >= 0); got 1.5" in text and "got 0" in text
    assert "usage: /set TYPE=VALUE" in text
    assert text.count("empty prompt") == 2
    assert "no-such-place: no such environment file" in text and "staying in environment A" in text
    assert "usage: /env NAME" in text
    assert "not UTF-8" in text
    assert "Trial 1 in B" in text and "/undo" in text[text.find("Commands:"):]
    assert "profile saved" in text and "Traceback" not in err + text
    assert "Never read" not in text.split("/quit")[-1]
    data = check_paper_session(out)
    assert len(data["history"]) == 5                     # bad lines changed nothing


def spawn(*args, cwd):
    env = {**os.environ, "PROMPT_TOOLKIT_NO_CPR": "1", "COLUMNS": "120", "TERM": "xterm"}
    child = pexpect.spawn(sys.executable, ["-m", "chatmpc_cli", *map(str, args)], cwd=str(cwd), env=env,
                          encoding="utf-8", timeout=180, dimensions=(50, 120))
    return child


@pytest.mark.slow
def test_chat_through_a_terminal_then_resume_and_leave_with_ctrl_c(tmp_path):
    out = tmp_path / "out"
    child = spawn("chat", "--env", "A", "--out", out, cwd=tmp_path)
    child.expect("Trial 1 in A")
    child.expect("chatmpc>")
    for line, expected in [(PAPER[0], "Trial 2 in A"), (PAPER[1], "Trial 3 in A"), ("/undo", "Trial 4 in A"),
                           ("/env B", "Trial 1 in B")]:
        child.sendline(line)
        child.expect(expected)
        child.expect("chatmpc>")
    child.sendline("/quit")
    child.expect("profile saved")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0
    check_paper_session(out)
    history = (out / "chat-history.txt").read_text()
    assert PAPER[0] in history and "/env B" in history            # typed lines are remembered

    # a second session resumes the profile's theta; Ctrl-C leaves cleanly and keeps it
    child = spawn("chat", "--env", "B", "--out", out, cwd=tmp_path)
    child.expect("resumed profile")
    child.expect("Trial 1 in B")
    child.expect("vase=0.2  toy=0.4")
    child.expect("chatmpc>")
    child.sendline("Keep away from the toy.")
    child.expect("Trial 2 in B")
    child.expect("chatmpc>")
    child.sendcontrol("c")
    child.expect("profile saved")
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0
    data = load(out / "profile.json")
    assert data["theta"] == {"vase": 0.2, "toy": 0.2}
    assert len(data["history"]) == 7 and data["history"][5]["kind"] == "start"
    assert data["history"][6]["prompt"] == "Keep away from the toy."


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
    assert result.returncode == 2 and "exists and is not a folder" in result.stderr
    assert blocker.read_text() == "a file"
