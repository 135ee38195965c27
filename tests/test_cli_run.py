"""`chatmpc run`: the picture, the JSON record, and a clear one-line error for every bad input."""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from typer.testing import CliRunner

from chatmpc_cli.cli import app
from conftest import chatmpc

DATA = Path(__file__).parent / "data"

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
    picture = out / "run-A-vase0.2-toy0.4.png"            # named by its gammas
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "picture: pics/run-A-vase0.2-toy0.4.png" in result.stdout   # relative to where the user is
    data = json.loads(record.read_text())
    for key in ("environment", "gamma", "reached_goal", "steps", "states", "inputs",
                "min_clearance", "softened_steps", "steps_inside_margin", "step_solve_seconds"):
        assert key in data
    assert data["environment"] == "A" and data["gamma"] == {"vase": 0.2, "toy": 0.4}
    assert data["reached_goal"] is True and data["softened_steps"] == data["steps_inside_margin"] == 0
    assert len(data["states"]) == data["steps"] + 1 and data["states"][0] == [-5.0, -5.0, 0.0, 0.0]
    assert len(data["inputs"]) == len(data["step_solve_seconds"]) == data["steps"]
    assert len(data["min_clearance"]) == 2
    for word in ("goal reached", "min clearance vase", "softened steps", "median"):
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
    ("zero horizon", GOOD + "controller: {horizon: 0}\n", "controller.horizon': must be at least 2"),
    ("fractional horizon", GOOD + "controller: {horizon: 2.5}\n", "controller.horizon': must be a whole number"),
    ("unknown controller key", GOOD + "controller: {gain: 2}\n", "controller.gain': unknown key"),
    ("goal inside margin", GOOD.replace("goal: [0.0, 0.0]", "goal: [-1.1, -3.2]"),
     "field 'goal': position (-1.1, -3.2) lies inside the margin of obstacles[0]"),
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
        (["--env", "A", "--gamma", "cat=0.3"], "no obstacle of type 'cat' here; types are vase, toy"),
        (["--env", "A", "--gamma", "vase=0.2", "--gamma", "VASE=0.3"], "--gamma vase given twice (0.2 and 0.3)"),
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


def test_runs_with_other_gammas_keep_their_own_pictures_named_by_gamma(tmp_path):
    from chatmpc_cli.drawing import legend_texts
    from chatmpc_cli.environment_file import load_environment
    from chatmpc_cli.episode import run_episode
    from chatmpc_cli.pictures import draw_run, drawing_of

    env = load_environment("A")
    paths = set()
    for gamma in ({"vase": 0.2, "toy": 0.4}, {"vase": 0.4, "toy": 0.4}, {"vase": 0.2, "toy": 0.8}):
        episode = run_episode(env, gamma)
        paths.add(draw_run(env, episode, tmp_path))
        (text,) = legend_texts([drawing_of(0, "γ vase 0.2, toy 0.4", episode)])
        assert "Trial" not in text                      # a one-shot run is not "Trial 1"
    assert len(paths) == 3 and all(p.read_bytes()[:4] == b"\x89PNG" for p in paths)


def test_version():
    result = chatmpc("--version")
    assert result.returncode == 0 and result.stdout.strip() == "chatmpc 0.1.0"


def test_environment_names_and_types_in_any_case(tmp_path):
    record = tmp_path / "r.json"
    result = chatmpc("run", "--env", "a", "--gamma", "VASE=0.2", "--gamma", "Toy=0.8", "--out", tmp_path,
                     "--json", record, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    data = json.loads(record.read_text())
    assert data["environment"] == "A" and data["gamma"] == {"vase": 0.2, "toy": 0.8}


def test_a_run_that_misses_the_goal_says_so_in_red_and_fails_only_when_strict(tmp_path):
    path = _bad(tmp_path, GOOD + "controller: {max_steps: 3}\n")
    relaxed = chatmpc("run", "--env", path, "--out", tmp_path, cwd=tmp_path)
    assert relaxed.returncode == 0, relaxed.stderr
    assert "goal not reached" in relaxed.stderr and "--strict" in relaxed.stderr
    result, output = invoke("run", "--env", path, "--out", tmp_path)
    assert "\x1b[" not in output or "31m" in output     # red where the output is a terminal
    strict = chatmpc("run", "--env", path, "--out", tmp_path, "--strict", cwd=tmp_path)
    assert strict.returncode == 1 and "goal not reached" in strict.stderr and "Traceback" not in strict.stderr
    reached = chatmpc("run", "--env", "A", "--out", tmp_path, "--strict", cwd=tmp_path)
    assert reached.returncode == 0 and "goal not reached" not in reached.stderr


def test_a_run_that_enters_a_margin_says_so_and_fails_when_strict(tmp_path):
    """Started head-on at 4 m/s, the robot cannot keep out of the vase's margin: it is inside
    for two states (h < 0), which the run says, and --strict fails on."""
    args = ("run", "--env", DATA / "head_on.yaml", "--out", tmp_path)
    relaxed = chatmpc(*args, cwd=tmp_path)
    assert relaxed.returncode == 0 and "inside a margin at 2 states" in relaxed.stderr, relaxed.stderr
    strict = chatmpc(*args, "--strict", cwd=tmp_path)
    assert strict.returncode == 1 and "inside a margin" in strict.stderr and "Traceback" not in strict.stderr


@pytest.mark.parametrize("command", [[], ["run"], ["chat"], ["replay"], ["interpret"], ["study"]])
def test_help_shows_no_type_placeholders_and_one_spelling_of_theta(command):
    result, output = invoke(*command, "--help")
    assert result.exit_code == 0, output
    for placeholder in ("<bool>", "<str>", "<path>", "<int>", "<float>", "<list[str]>", "{", "theta", "Theta"):
        assert placeholder not in output, (placeholder, output)
    if command and command[0] not in ("run", "study"):
        assert "θ" in output


def test_a_model_name_that_is_no_folder_is_refused_without_talk_of_a_hub(tmp_path):
    result = chatmpc("interpret", "--model", "no-such-model", "Keep away from the vase.", cwd=tmp_path)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert "no-such-model: no such model folder" in result.stderr and "never downloaded" in result.stderr
    for word in ("huggingface", "hub", "connect", "http"):
        assert word not in result.stderr.lower()


def test_the_fast_imports_leave_every_library_whole():
    code = textwrap.dedent(
        """
        import sys
        from chatmpc_cli.lazy import import_plotext
        from chatmpc_cli.environment_file import load_environment
        from chatmpc_cli.episode import run_episode
        episode = run_episode(load_environment("A"))
        assert episode.reached_goal and "cvxpy" not in sys.modules   # the direct path needs no cvxpy
        plotext = import_plotext()
        assert plotext.figure is not None
        print("OK")
        """
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0 and "OK" in result.stdout, result.stderr


def test_the_readme_says_how_to_install_in_a_virtual_environment_and_with_cpu_torch():
    from conftest import ROOT

    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    quick = readme[readme.index("## Quick start"):readme.index("## Commands")]
    assert "python3 -m venv" in quick and "CUDA build" in quick
    assert "pip install torch --index-url https://download.pytorch.org/whl/cpu" in quick
    assert quick.index("download.pytorch.org") < quick.rindex("pip install .")     # torch first, then ChatMPC
