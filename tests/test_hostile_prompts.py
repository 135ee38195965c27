"""Hostile battery: prompt files and standard input, generated and named; replay's
slash lines, its record trial by trial, --resume, and one rule for line ends."""

from __future__ import annotations

import io
import json
import re
import signal
import subprocess
import sys
import time

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from chatmpc_cli.inputs import iter_lines, split_lines
from chatmpc_cli.replay import COMMANDS, PromptFileError, read_prompt_file
from conftest import this_checkout
from hostile import STABLE, explain, invoke, record

PIECES = ["Separate from the vase.", "You don't have to be so careful about the toy.", "/set vase=0.1", "/set toy=2",
          "/set vase", "/SET Vase=0.3", "/undo", "/undo now", "/reset", "/env B", "/env", "/gamma", "/help", "/quit",
          "/", "//", "# comment", "", "   ", "[/bold]", "\x1b[31m", "a\x00b", "caf\xe9", "\u2028", "\u0085", "\x0c",
          "\ufeff", "/set glass table=0.5", "x" * 12_000, "/set vase=nan", "/set vase=1e400", "/set vase=1.0000001"]
ENDS = ["\n", "\r\n", "\r", "", "\n\n"]


@st.composite
def prompt_files(draw) -> bytes:
    parts = draw(st.lists(st.tuples(st.sampled_from(PIECES), st.sampled_from(ENDS)), max_size=8))
    data = "".join(p + e for p, e in parts).encode("utf-8", "surrogatepass")
    if draw(st.booleans()):
        data = data.replace(b"\xc3\xa9", b"\xe9")                 # Latin-1 bytes: not UTF-8
    return data


def expected_lines(data: bytes) -> list[bytes]:
    """The rule, written out independently: LF, CRLF or a lone CR end a line."""
    lines = re.split(rb"\r\n|\r|\n", data)
    return lines[:-1] if lines and lines[-1] == b"" else lines


@settings(max_examples=300, suppress_health_check=list(HealthCheck), **STABLE)
@given(data=prompt_files())
def test_a_generated_prompt_file_is_read_by_the_rule_or_refused_in_one_line(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("p") / "p.txt"
    path.write_bytes(data)
    try:
        lines = read_prompt_file(path)
    except PromptFileError as exc:
        assert "\n" not in str(exc) and str(path) in str(exc) and len(str(exc)) < 400
        record("prompt files: generated (hypothesis)", "error")
        return
    record("prompt files: generated (hypothesis)", "accepted")
    raw = expected_lines(data)
    for line in lines:
        assert line.text == raw[line.number - 1].decode("utf-8-sig" if line.number == 1 else "utf-8").strip()
        assert not set(line.text) & set("\r\n\u2028\x00") and not line.text.startswith("#")
        if line.text.startswith("/"):
            assert line.command in COMMANDS                     # a slash line is a command, never a sentence


@settings(max_examples=200, suppress_health_check=list(HealthCheck), **STABLE)
@given(data=st.binary(max_size=200).map(lambda b: b.replace(b"a", b"\r").replace(b"b", b"\n")),
       chunks=st.lists(st.integers(1, 7), min_size=1, max_size=50))
def test_lines_are_the_same_however_the_stream_arrives(data, chunks):
    class Trickle(io.RawIOBase):
        def __init__(self):
            self.data, self.k = data, 0

        def read1(self, n=-1):
            size = chunks[self.k % len(chunks)]
            self.k += 1
            out, self.data = self.data[:size], self.data[size:]
            return out

    assert list(iter_lines(Trickle())) == expected_lines(data) == split_lines(data)


def test_an_overlong_line_is_skipped_not_held_in_memory():
    data = b"first\n" + b"z" * 300_000 + b"\nlast\n"
    assert split_lines(data, max_bytes=1000) == [b"first", None, b"last"]


@pytest.mark.parametrize("line, words", [
    ("/gamma", "not a command a prompt file can hold"),
    ("/quit", "not a command a prompt file can hold"),
    ("/", "not a command a prompt file can hold"),
    ("/undo now", "/undo takes nothing after it"),
    ("/set vase", "usage /set TYPE=VALUE"),
    ("/set vase=lots", "usage /set TYPE=VALUE ('lots' is not a number)"),
    ("/set vase=1.0000001", "must lie in [0.01, 1] (above 1 the barrier no longer keeps h >= 0); got 1.0000001"),
    ("/set vase=nan", "must be a finite number"),
    ("/env", "usage /env NAME or /env PATH"),
    ("/set glass=0.3", "/set: no obstacle of type 'glass' in environment A"),
    ("/env nowhere", "nowhere: no such environment file"),
    ("bell \x07 here", "control character (U+0007)"),
    ("two\u2028lines", "control character (U+2028)"),
])
def test_bad_slash_lines_are_refused_with_their_line_before_anything_runs(tmp_path, line, words):
    (tmp_path / "p.txt").write_text(f"Separate from the vase.\n{line}\n", encoding="utf-8")
    outcome, result = invoke("prompt files: named, through replay", "replay", tmp_path / "p.txt", "--env", "A",
                             "--out", tmp_path / "o")
    assert outcome == "error" and result.exit_code == 2, explain(outcome, result)
    assert "line 2" in result.stderr and words in result.stderr, result.stderr
    assert "Trial" not in result.output and not (tmp_path / "o").exists()


@pytest.mark.slow
def test_slash_lines_are_commands_in_replay(tmp_path):
    """'/set vase=0.1' sets gamma (it was read as a sentence and raised it to 0.8)."""
    (tmp_path / "p.txt").write_bytes(b"/set vase=0.1\r/SET Toy=0.3\r\n/undo\n/reset\n/env B\n"
                                     b"Separate from the vase.\n")
    outcome, result = invoke("prompt files: commands, through replay", "replay", tmp_path / "p.txt", "--env", "A",
                             "--out", tmp_path / "o", "--json", tmp_path / "r.json")
    assert outcome == "accepted", explain(outcome, result)
    trials = json.loads((tmp_path / "r.json").read_text())["environments"][0]["trials"]
    assert [t["gamma"] for t in trials] == [{"vase": 0.4, "toy": 0.4}, {"vase": 0.1, "toy": 0.4},
                                            {"vase": 0.1, "toy": 0.3}, {"vase": 0.1, "toy": 0.4},
                                            {"vase": 0.4, "toy": 0.4}, {"vase": 0.4, "toy": 0.4},
                                            {"vase": 0.2, "toy": 0.4}]
    assert [t["line"] for t in trials] == [None, 1, 2, 3, 4, 5, 6]
    assert [t["command"] for t in trials][1:6] == ["/set vase=0.1", "/SET Toy=0.3", "/undo", "/reset", "/env B"]
    assert [t["environment"] for t in trials] == ["A"] * 5 + ["B"] * 2 and trials[6]["marker"] == {"vase": -1, "toy": 0}
    assert all(t["prompt"] is None for t in trials[:6])
    assert not (tmp_path / "o" / "replay-progress.jsonl").exists()            # a complete replay leaves none
    report = (tmp_path / "o" / "report.md").read_text()
    assert "| 2 | /set vase=0.1 |" in report and "## Environment B" in report


@pytest.mark.slow
def test_interpret_and_replay_split_lines_by_one_rule(tmp_path):
    data = "Keep away from the vase.\rbad\u2028line\r\nYou can get closer to the toy.\n".encode()
    (tmp_path / "p.txt").write_bytes(data)
    outcome, result = invoke("prompt files: line ends, through interpret", "interpret", "--env", "A", "--json",
                             input=data)
    assert outcome == "error" and result.exit_code == 1, explain(outcome, result)
    assert "error: line 2: the prompt contains a control character (U+2028)" in result.stderr
    answers = [json.loads(line) for line in result.stdout.splitlines()]
    assert [a["prompt"] for a in answers] == ["Keep away from the vase.", "You can get closer to the toy."]
    outcome, result = invoke("prompt files: line ends, through replay", "replay", tmp_path / "p.txt", "--env", "A",
                             "--out", tmp_path / "o")
    assert outcome == "error" and "line 2: the prompt contains a control character (U+2028)" in result.stderr


def _paper_lines(n: int) -> bytes:
    pieces = [b"Separate from the vase.", b"You don't have to be so careful about the toy.", b"/set vase=0.3",
              b"Keep away from the toy.", b"/undo", b"/reset"]
    return b"\n".join(pieces[k % len(pieces)] for k in range(n)) + b"\n"


def _same_replay(a: dict, b: dict) -> None:
    """Two replay records agree on every line's trial: theta, marker, steps, and the
    route to within solver tolerance (a resumed controller starts afresh)."""
    import numpy as np

    assert [len(e["trials"]) for e in a["environments"]] == [len(e["trials"]) for e in b["environments"]]
    for ea, eb in zip(a["environments"], b["environments"]):
        for ta, tb in zip(ea["trials"], eb["trials"]):
            assert {k: v for k, v in ta.items() if k != "episode"} == {k: v for k, v in tb.items() if k != "episode"}
            assert ta["episode"]["steps"] == tb["episode"]["steps"]
            assert np.allclose(ta["episode"]["states"], tb["episode"]["states"], atol=1e-3)


@pytest.mark.slow
def test_an_interrupted_replay_keeps_its_trials_and_resume_carries_on(tmp_path, monkeypatch):
    from chatmpc_cli.cli import replay_run

    prompts = tmp_path / "p.txt"
    prompts.write_bytes(_paper_lines(8))
    args = ["replay", prompts, "--env", "A", "--env", "B"]
    outcome, result = invoke("replay: uninterrupted", *args, "--out", tmp_path / "whole", "--json", tmp_path / "w.json")
    assert outcome == "accepted", explain(outcome, result)

    real, calls = replay_run.trial_runner, []

    def ctrl_c_at_trial_12(*a):
        calls.append(a)
        if len(calls) == 12:
            raise KeyboardInterrupt                     # as Ctrl-C in the middle of the 12th trial
        return real(*a)

    monkeypatch.setattr(replay_run, "trial_runner", ctrl_c_at_trial_12)
    out, record_path = tmp_path / "cut", tmp_path / "c.json"
    outcome, result = invoke("replay: interrupted", *args, "--out", out, "--json", record_path)
    assert result.exit_code == 130 and "interrupted after 11 finished trials" in result.stderr, explain(outcome, result)
    kept = json.loads(record_path.read_text())
    assert kept["complete"] is False and [len(e["trials"]) for e in kept["environments"]] == [9, 2]
    assert len((out / "replay-progress.jsonl").read_text().splitlines()) == 1 + 11
    monkeypatch.setattr(replay_run, "trial_runner", real)
    outcome, result = invoke("replay: again without --resume", *args, "--out", out)
    assert outcome == "error" and "add --resume to carry on" in result.stderr        # the kept trials stay kept
    assert len((out / "replay-progress.jsonl").read_text().splitlines()) == 1 + 11

    outcome, result = invoke("replay: resumed", *args, "--out", out, "--json", record_path, "--resume")
    assert outcome == "accepted" and "resuming: 11 finished trials" in result.output, explain(outcome, result)
    assert result.output.count("  Trial ") == 18 - 11                       # only the rest ran
    resumed, whole = json.loads(record_path.read_text()), json.loads((tmp_path / "w.json").read_text())
    assert resumed["complete"] is True
    _same_replay(resumed, whole)
    assert not (out / "replay-progress.jsonl").exists()

    prompts.write_bytes(_paper_lines(7))                                    # another replay: not resumed
    invoke("replay: uninterrupted", *args, "--out", out)
    (out / "replay-progress.jsonl").write_text(json.dumps({"replay_progress": 1, "prompts": "other"}) + "\n")
    outcome, result = invoke("replay: resume of another replay", *args, "--out", out, "--resume")
    assert outcome == "error" and "is the progress of another replay" in result.stderr


@pytest.mark.slow
def test_ctrl_c_stops_a_replay_at_once_and_kill_9_keeps_the_finished_trials(tmp_path):
    prompts = tmp_path / "p.txt"
    prompts.write_bytes(b"/set vase=0.3\n/undo\n/set toy=0.2\n/reset\n" * 15)   # commands: no model to load
    for how in (signal.SIGINT, signal.SIGKILL):
        out = tmp_path / how.name
        child = subprocess.Popen([sys.executable, "-m", "chatmpc_cli", "replay", prompts, "--env", "B", "--out", out],
                                 env=this_checkout(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        progress = out / "replay-progress.jsonl"
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and (not progress.exists() or progress.read_text().count("\n") < 6):
            time.sleep(0.1)
        child.send_signal(how)
        sent = time.monotonic()
        try:
            _, err = child.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            child.kill()
            record(f"replay: {how.name} mid-run, finished trials kept", "hang")
            pytest.fail(f"replay did not stop within 30 s of {how.name}")
        outcome = "traceback" if "Traceback" in err else "interrupted" if how == signal.SIGINT else "accepted"
        record(f"replay: {how.name} mid-run, finished trials kept", outcome)
        assert time.monotonic() - sent < 10 and "Traceback" not in err
        done = [json.loads(line) for line in progress.read_text().splitlines()[1:]]
        assert len(done) >= 5 and [d["record"]["trial"] for d in done] == list(range(1, len(done) + 1))
        if how == signal.SIGINT:
            assert child.returncode == 130 and f"interrupted after {len(done)} finished trials" in err
        else:
            assert child.returncode == -signal.SIGKILL


def test_records_are_standard_json_with_a_reason_for_every_null():
    from chatmpc_cli.files import json_text

    text = json_text({"cost": float("inf"), "states": [[0.0, float("-inf")], [float("nan"), 1.0]], "ok": 2})
    data = json.loads(text, parse_constant=lambda c: pytest.fail(f"non-standard JSON {c}"))
    assert data["cost"] is None and data["states"] == [[0.0, None], [None, 1.0]] and data["ok"] == 2
    assert data["null_reasons"] == {"/cost": "Infinity", "/states/0/1": "-Infinity", "/states/1/0": "NaN"}


@pytest.mark.slow
def test_markup_and_escapes_in_typed_lines_and_type_names_are_printed_inert(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    from hostile import GOOD_ENV

    (tmp_path / "m.yaml").write_text(GOOD_ENV.replace("type: vase", 'type: "[/bold]"'), encoding="utf-8")
    lines = "\x1b[2J[red]Keep[/red] away\n/env m.yaml\n/set [/bold]=0.3\n/gamma\n/quit\n"
    outcome, result = invoke("terminal: markup and escapes, through chat", "chat", "--env", "A", "--out", "o",
                             input=lines)
    assert outcome == "accepted", explain(outcome, result)
    text = result.output
    assert "\x1b" not in text and "\\x1b[2J[red]Keep[/red] away" in text          # echoed as typed, inert
    assert "now in environment T" in text and "θ in T: [/bold]=0.3" in text and "min clearance [/bold]" in text
    (tmp_path / "p.txt").write_text("/set [/bold]=0.2\n")
    outcome, result = invoke("terminal: markup in types, through replay", "replay", "p.txt", "--env", "m.yaml",
                             "--out", "o2")
    assert outcome == "accepted" and "[/bold]=0.2" in result.output, explain(outcome, result)
