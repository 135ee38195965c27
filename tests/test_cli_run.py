"""`chatmpc run`: the picture, the JSON record, and a clear one-line error for every bad input."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest
from typer.testing import CliRunner

from chatmpc_cli.cli import app
from conftest import chatmpc

GOOD = textwrap.dedent(
    """\
    name: T
    start: [-5.0, -5.0, 0.0, 0.0]
    goal: [0.0, 0.0]
    obstacles:
      - {type: vase, position: [-1.0, -3.0], margin: 0.5}
      - {type: toy,  position: [-3.0, -1.0], margin: 0.5}
    """
)

runner = CliRunner()


def invoke(*args):
    result = runner.invoke(app, list(map(str, args)))
    return result, result.output          # stdout and stderr together


def test_run_writes_picture_and_json_record(tmp_path):
    out = tmp_path / "pics"
    record = tmp_path / "a.json"
    result = chatmpc("run", "--env", "A", "--gamma", "vase=0.2", "--out", out, "--json", record, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    picture = out / "run-A.png"
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert str(picture) in result.stdout
    data = json.loads(record.read_text())
    for key in ("environment", "gamma", "reached_goal", "steps", "states", "inputs",
                "min_clearance", "barrier_violations", "step_solve_seconds"):
        assert key in data
    assert data["environment"] == "A" and data["gamma"] == {"vase": 0.2, "toy": 0.4}
    assert data["reached_goal"] is True and data["barrier_violations"] == 0
    assert len(data["states"]) == data["steps"] + 1 and data["states"][0] == [-5.0, -5.0, 0.0, 0.0]
    assert len(data["inputs"]) == len(data["step_solve_seconds"]) == data["steps"]
    assert len(data["min_clearance"]) == 2
    for word in ("goal reached", "min clearance vase", "barrier violations", "median"):
        assert word in result.stdout


def test_help_and_run_do_not_import_the_language_model(tmp_path):
    code = textwrap.dedent(
        f"""
        import sys
        from chatmpc_cli import cli
        for argv in (["--help"], ["run", "--env", "B", "--out", {str(tmp_path)!r}]):
            sys.argv = ["chatmpc", *argv]
            try:
                cli.main()
            except SystemExit as exc:
                assert not exc.code, exc.code
        heavy = [m for m in ("torch", "sentence_transformers", "transformers") if m in sys.modules]
        print("HEAVY", heavy)
        """
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert "HEAVY []" in result.stdout


def _bad(tmp_path, text):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    return path


BAD_FILES = [
    ("malformed", "start: [1, 2\nobstacles: {", "malformed YAML"),
    ("unknown top key", GOOD + "speed: 3\n", "field 'speed': unknown key"),
    ("missing key", GOOD.replace("goal: [0.0, 0.0]\n", ""), "field 'goal': is missing"),
    ("unknown obstacle key", GOOD.replace("margin: 0.5}", "margin: 0.5, colour: red}", 1), "obstacles[0].colour"),
    ("missing position", GOOD.replace("position: [-1.0, -3.0], ", ""), "obstacles[0].position': is missing"),
    ("wrong type", GOOD.replace("margin: 0.5}", "margin: big}", 1), "obstacles[0].margin': must be a number"),
    ("wrong shape", GOOD.replace("start: [-5.0, -5.0, 0.0, 0.0]", "start: [-5.0, -5.0]"), "field 'start': must have 4 numbers"),
    ("vector not a list", GOOD.replace("goal: [0.0, 0.0]", "goal: 3"), "field 'goal': must be a list of 2 numbers"),
    ("negative margin", GOOD.replace("margin: 0.5}", "margin: -0.5}", 1), "obstacles[0].margin': must be positive"),
    ("zero dt", GOOD + "controller: {dt: 0}\n", "controller.dt': must be positive"),
    ("zero horizon", GOOD + "controller: {horizon: 0}\n", "controller.horizon': must be at least 1"),
    ("fractional horizon", GOOD + "controller: {horizon: 2.5}\n", "controller.horizon': must be a whole number"),
    ("unknown controller key", GOOD + "controller: {gain: 2}\n", "controller.gain': unknown key"),
    ("start inside margin", GOOD.replace("start: [-5.0, -5.0, 0.0, 0.0]", "start: [-1.2, -3.1, 0.0, 0.0]"),
     "field 'start': position (-1.2, -3.1) lies inside the margin of obstacles[0]"),
    ("gamma0 above one", GOOD + "personalization: {gamma0: {vase: 1.5}}\n", "personalization.gamma0.vase': gamma must lie in [0.01, 1]"),
    ("gamma0 for absent type", GOOD + "personalization: {gamma0: {cat: 0.3}}\n", "personalization.gamma0.cat': no obstacle of this type"),
    ("empty obstacles", GOOD.split("obstacles:")[0] + "obstacles: []\n", "field 'obstacles': must be a non-empty list"),
    ("not a mapping", "- 1\n- 2\n", "must be a mapping"),
    ("empty file", "", "must be a mapping"),
    ("empty type", GOOD.replace("type: toy", "type: ''"), "obstacles[1].type': must be a non-empty word"),
]


@pytest.mark.parametrize("case,text,expected", BAD_FILES, ids=[c[0] for c in BAD_FILES])
def test_bad_environment_file_gives_one_line_error(tmp_path, case, text, expected):
    path = _bad(tmp_path, text)
    result, output = invoke("run", "--env", path, "--out", tmp_path)
    assert result.exit_code == 2, output
    assert "Traceback" not in output
    assert result.exception is None or isinstance(result.exception, SystemExit)
    assert expected in output
    assert str(path) in output
    error_lines = [line for line in output.splitlines() if line.startswith("error:")]
    assert len(error_lines) == 1


@pytest.mark.parametrize(
    "args,expected",
    [
        (["--env", "nowhere.yaml"], "nowhere.yaml: no such environment file"),
        (["--env", "A", "--gamma", "cat=0.3"], "no obstacle of type 'cat' in environment A"),
        (["--env", "A", "--gamma", "toy=1.3"], "gamma for toy must lie in [0.01, 1]"),
        (["--env", "A", "--gamma", "toy=0"], "gamma for toy must lie in [0.01, 1]"),
        (["--env", "A", "--gamma", "toy=1.0000001"], "got 1.0000001"),
        (["--env", "A", "--gamma", "toy=0.005"], "gamma for toy must lie in [0.01, 1]; got 0.005"),
        (["--env", "A", "--gamma", "toy"], "expected TYPE=VALUE"),
        (["--env", "A", "--gamma", "toy=abc"], "'abc' is not a number"),
    ],
)
def test_bad_options_give_one_line_error(tmp_path, args, expected):
    result, output = invoke("run", *args, "--out", tmp_path)
    assert result.exit_code == 2, output
    assert expected in output


def test_error_goes_through_the_real_entry_point_without_traceback(tmp_path):
    path = _bad(tmp_path, GOOD.replace("margin: 0.5}", "margin: 0}", 1))
    result = chatmpc("run", "--env", path, "--out", tmp_path)
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert result.stderr.strip().count("\n") == 0
    assert "obstacles[0].margin" in result.stderr and str(path) in result.stderr
