"""`chatmpc replay`: the paper's experiment from prompts/paper.txt, and bad input
refused with exit status 2 before anything is run or written."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from chatmpc_cli.cli import app
from conftest import PAPER_TRIALS, ROOT, chatmpc

PAPER = ROOT / "prompts" / "paper.txt"
PNG = b"\x89PNG\r\n\x1a\n"

runner = CliRunner()


def invoke(*args):
    result = runner.invoke(app, list(map(str, args)))
    return result, result.output


@pytest.mark.slow
def test_replay_of_the_paper_prompts_reproduces_the_paper_in_both_environments(tmp_path):
    out, record = tmp_path / "out", tmp_path / "replay.json"
    result = chatmpc("replay", PAPER, "--env", "A", "--env", "B", "--out", out, "--json", record, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    data = json.loads(record.read_text())
    assert [e["environment"] for e in data["environments"]] == ["A", "B"]
    for env in data["environments"]:
        trials = env["trials"]
        assert [t["trial"] for t in trials] == [1, 2, 3]
        assert [t["prompt"] for t in trials] == [None, "Separate from the vase.",
                                                 "You don't have to be so careful about the toy."]
        assert [t["marker"] for t in trials] == [None, {"vase": -1, "toy": 0}, {"vase": 0, "toy": 1}]
        assert [t["gamma"] for t in trials] == PAPER_TRIALS          # (0.4, 0.4) -> (0.2, 0.4) -> (0.2, 0.8)
        assert all(t["changed"] for t in trials)

        def min_clearance(trial, kind):
            e = trial["episode"]
            return min(c for t, c in zip(e["obstacle_types"], e["min_clearance"]) if t == kind)

        t1, t2, t3 = trials
        assert min_clearance(t2, "vase") > min_clearance(t1, "vase"), env["environment"]
        assert min_clearance(t3, "toy") < min_clearance(t2, "toy"), env["environment"]
        for t in trials:
            assert t["episode"]["reached_goal"] is True and t["episode"]["gamma"] == t["gamma"]
        for path in env["pictures"].values():
            assert open(path, "rb").read(8) == PNG
    names = [f"replay-paper-{n}" for n in ("map-A.png", "clearance-A.png", "map-B.png", "clearance-B.png")]
    for name in names:                    # named by the prompt file: no chat or other replay overwrites them
        assert (out / name).read_bytes()[:8] == PNG
    report = (out / "report.md").read_text()
    assert "## Environment A" in report and "## Environment B" in report
    assert "| 2 | Separate from the vase. | vase -1, toy 0 | vase=0.2, toy=0.4 |" in report
    assert "![map A](replay-paper-map-A.png)" in report and "![clearance B](replay-paper-clearance-B.png)" in report
    assert "Trial 3/3" in result.stdout and str(out / "report.md") in result.stdout
    assert sorted(p.name for p in out.iterdir()) == sorted(names + ["report.md"])


def write(tmp_path, name, content: bytes):
    path = tmp_path / name
    path.write_bytes(content)
    return path


@pytest.mark.parametrize(
    "content, message",
    [
        (None, "no such prompt file"),
        (b"", "is empty"),
        (b"# nothing but comments\n", "has no prompts"),
        (b"\x00\x01\x02binary", "binary file"),
        (b"Separate from the vase.\nzu nah an der Vase, bitte \xe4ndern\n", "line 2 is not valid UTF-8"),
    ],
    ids=["missing", "empty", "comments-only", "binary", "not-utf8"],
)
def test_a_bad_prompt_file_exits_2_and_writes_nothing(tmp_path, content, message):
    prompts = tmp_path / "prompts.txt"
    if content is not None:
        prompts.write_bytes(content)
    out = tmp_path / "out"
    result, text = invoke("replay", prompts, "--env", "A", "--out", out, "--json", tmp_path / "r.json")
    assert result.exit_code == 2, text
    assert message in text and "Traceback" not in text
    assert not out.exists() and not (tmp_path / "r.json").exists()


def test_every_environment_is_checked_before_anything_runs(tmp_path):
    prompts = write(tmp_path, "p.txt", b"Separate from the vase.\n")
    out = tmp_path / "out"
    result, text = invoke("replay", prompts, "--env", "A", "--env", "nowhere", "--out", out)
    assert result.exit_code == 2 and "nowhere: no such environment file" in text
    assert "Trial" not in text and not out.exists()
    bad = write(tmp_path, "bad.yaml", b"start: [0, 0, 0, 0]\ngoal: [1, 1]\nobstacles: []\n")
    result, text = invoke("replay", prompts, "--env", bad, "--out", out)
    assert result.exit_code == 2 and "field 'obstacles'" in text and not out.exists()


@pytest.mark.parametrize(
    "content, message",
    [
        (b"{broken", "not valid JSON"),
        (b'{"format": 7, "theta": {"vase": 0.2}}', "format version 7"),
        (b'{"format": 1, "theta": {"cat": 0.2}}', "for obstacle types cat"),
        (b'{"format": 1, "theta": {"vase": 0.2}, "updater_state": {"vase": {"last": 5}}}',
         "field 'updater_state.vase.last' must be -1, 0 or +1; got 5; replay only reads it"),
        (b'{"format": 1, "theta": {"vase": 0.2, "VASE": 0.3}}', "'VASE' and 'vase' both name type 'vase'"),
    ],
    ids=["corrupt", "other-version", "other-types", "bad-updater-state", "one-type-twice"],
)
def test_a_bad_profile_exits_2_and_is_left_alone(tmp_path, content, message):
    prompts = write(tmp_path, "p.txt", b"Separate from the vase.\n")
    profile = write(tmp_path, "profile.json", content)
    result, text = invoke("replay", prompts, "--env", "A", "--profile", profile, "--out", tmp_path / "out")
    assert result.exit_code == 2 and message in text
    assert profile.read_bytes() == content and not (tmp_path / "out").exists()


def test_an_output_folder_that_is_a_file_is_refused_up_front(tmp_path):
    prompts = write(tmp_path, "p.txt", b"Separate from the vase.\n")
    blocker = write(tmp_path, "out", b"a file")
    result, text = invoke("replay", prompts, "--env", "A", "--out", blocker)
    assert result.exit_code == 2 and "is a regular file, not a folder" in text and blocker.read_bytes() == b"a file"


def test_ctrl_c_while_the_pictures_are_drawn_keeps_the_trials_for_resume(tmp_path, monkeypatch):
    """The trials are done and kept; a Ctrl-C while the pictures are drawn says so, and --resume
    draws them."""
    from typer.testing import CliRunner

    from chatmpc_cli.cli import app
    from chatmpc_cli.session import Session

    prompts = tmp_path / "p.txt"
    prompts.write_text("/set vase=0.2\n", encoding="utf-8")
    args = ["replay", str(prompts), "--env", "A", "--out", str(tmp_path / "out")]

    def ctrl_c(self, key):
        raise KeyboardInterrupt

    monkeypatch.setattr(Session, "draw_pictures", ctrl_c)
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 130, result.output
    assert "interrupted after 2 finished trials" in result.stderr and "--resume" in result.stderr
    assert not (tmp_path / "out" / "report.md").exists()
    monkeypatch.undo()
    again = CliRunner().invoke(app, args + ["--resume"])
    assert again.exit_code == 0, again.output
    assert (tmp_path / "out" / "report.md").is_file()
