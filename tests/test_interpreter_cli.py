"""`chatmpc interpret`: JSON lines, tables, standard input, and one clear line per bad input."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from chatmpc_cli.cli import app
from conftest import chatmpc

DATA = Path(__file__).resolve().parent / "data"
runner = CliRunner()
pytestmark = pytest.mark.slow          # these load the real sentence model (once per session)


def invoke(*args, input=None):
    return runner.invoke(app, ["interpret", *map(str, args)], input=input)


def json_lines(text):
    return [json.loads(line) for line in text.splitlines() if line.startswith("{")]


def test_paper_prompts_as_json_lines_carry_theta():
    result = invoke("--env", "A", "--json", "Separate from the vase.",
                    "You don't have to be so careful about the toy.")
    assert result.exit_code == 0, result.output
    first, second = json_lines(result.stdout)
    assert first == {
        "prompt": "Separate from the vase.",
        "marker": {"vase": -1, "toy": 0},
        "gamma_before": {"vase": 0.4, "toy": 0.4},
        "gamma_after": {"vase": 0.2, "toy": 0.4},
        "note": first["note"],
        "confidence": first["confidence"],
        "alternatives": first["alternatives"],
        "question": None,
        # the adaptive updater's: "further" asked at 0.4, so the wish lies below 0.4
        "updater_state": {"vase": {"last": -1, "exponent": 1.0, "run": 1, "high": 0.4}},
    }
    assert 0.6 <= first["confidence"] <= 1
    assert all(set(a) == {"marker", "confidence"} and a["marker"] != first["marker"] for a in first["alternatives"])
    assert second["marker"] == {"vase": 0, "toy": 1}
    assert second["gamma_before"] == {"vase": 0.2, "toy": 0.4}
    assert second["gamma_after"] == {"vase": 0.2, "toy": 0.8}


def test_reads_one_prompt_per_line_from_stdin_and_skips_blank_lines():
    stdin = b"Keep away from the cat.\n\n   \nYou can go nearer to the glass table.\r\n"
    result = invoke("--env", DATA / "kitchen.yaml", "--json", input=stdin)
    assert result.exit_code == 0, result.output
    lines = json_lines(result.stdout)
    assert [r["marker"] for r in lines] == [{"cat": -1, "glass table": 0}, {"cat": 0, "glass table": 1}]
    assert lines[1]["gamma_before"] == lines[0]["gamma_after"]
    assert lines[1]["gamma_after"]["glass table"] == pytest.approx(0.6)      # d = 1.5 for the table


def test_table_output_shows_marker_and_gamma():
    result = invoke("--env", "A", "Stay away from the vase, but you can get closer to the toy")
    assert result.exit_code == 0, result.output
    assert "vase" in result.stdout and "+1" in result.stdout and "-1" in result.stdout
    assert "0.2" in result.stdout and "0.8" in result.stdout


def test_nothing_to_change_is_said_in_the_note():
    result = invoke("--env", "A", "--json", "Hello")
    (line,) = json_lines(result.stdout)
    assert line["gamma_after"] == line["gamma_before"] and "no change" in line["note"]


def test_additive_update_stops_at_the_lower_bound():
    result = invoke("--env", "A", "--json", "--update", "additive", "--update-constant", "0.5",
                    "Give the vase much more room.")
    (line,) = json_lines(result.stdout)
    assert line["gamma_after"]["vase"] == pytest.approx(0.01)
    assert "lower bound 0.01" in line["note"]


def test_additive_update_steps_by_a_tenth_unless_told():
    result = invoke("--env", "A", "--json", "--update", "additive", "Give the vase much more room.")
    (line,) = json_lines(result.stdout)
    assert line["gamma_after"]["vase"] == pytest.approx(0.3)        # 0.4 - 0.1, not 0.4 - d with d = 2


@pytest.mark.parametrize(
    "stdin, message",
    [
        (b"\xff\xfe not utf-8\n", "line 1: not valid UTF-8"),
        (b"stay \x01 away from the vase\n", "line 1: the prompt contains a control character"),
        (b"x" * 100_000 + b"\n", "line 1: the prompt is too long"),
    ],
)
def test_bad_lines_are_reported_and_the_rest_goes_on(stdin, message):
    result = invoke("--env", "A", "--json", input=stdin + b"Keep away from the vase.\n")
    assert result.exit_code == 1
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.output
    (line,) = json_lines(result.stdout)
    assert line["marker"] == {"vase": -1, "toy": 0}


def test_an_empty_argument_is_an_error():
    result = invoke("--env", "A", "--json", "   ", "Keep away from the vase.")
    assert result.exit_code == 1
    assert "prompt 1: the prompt is empty" in result.stderr
    assert len(json_lines(result.stdout)) == 1


def test_a_folder_that_is_not_a_model_stops_at_once(tmp_path):
    result = invoke("--env", "A", "--model", tmp_path, "Keep away from the vase.")
    assert result.exit_code == 2
    assert "not a SentenceTransformer model folder" in result.stderr
    assert result.stdout == "" and "Traceback" not in result.output


@pytest.mark.parametrize(
    "args, message",
    [
        (["--update", "exponential"], "--update 'exponential'"),
        (["--update-constant", "0.5"], "--update-constant 0.5"),           # the ratio d must be above 1
        (["--env", "nowhere.yaml"], "no such environment file"),
    ],
)
def test_bad_options_are_one_line(args, message):
    result = invoke(*args, "Keep away from the vase.")
    assert result.exit_code == 2
    assert message in result.stderr


def test_the_command_as_a_process_reads_stdin(tmp_path):
    result = chatmpc("interpret", "--env", "A", "--json",
                     input="Separate from the vase.\n\nHello\n", cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    lines = json_lines(result.stdout)
    assert [r["marker"]["vase"] for r in lines] == [-1, 0]
    assert "Traceback" not in result.stderr


def test_help_does_not_load_torch():
    code = ("import sys; from typer.testing import CliRunner; from chatmpc_cli.cli import app; "
            "r = CliRunner().invoke(app, ['interpret', '--help']); "
            "print(r.exit_code, 'torch' in sys.modules)")
    import subprocess

    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["0", "False"]


def test_an_unsure_reading_is_shown_with_its_question_and_not_applied(tmp_path):
    env = tmp_path / "shelf.yaml"
    env.write_text("start: [0, 0, 0, 0]\ngoal: [5, 5]\nobstacles:\n  - {type: bookshelf, position: [2, 2]}\n"
                   "  - {type: cat, position: [3, 4], aliases: [Mittens]}\n")
    result = invoke("--env", env, "--json", "You can pass the bookcase closer.", "Keep away from mittens.")
    assert result.exit_code == 0, result.output
    unsure, alias = json_lines(result.stdout)
    assert unsure["question"] == "Come closer to the bookshelf (your 'bookcase')?"
    assert unsure["marker"] == {"bookshelf": 1, "cat": 0}                    # the reading ...
    assert unsure["gamma_after"] == unsure["gamma_before"]                   # ... not applied
    assert "not applied" in unsure["note"] and unsure["confidence"] < 0.75
    assert alias["question"] is None and alias["marker"] == {"bookshelf": 0, "cat": -1}
