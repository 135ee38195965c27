"""Hostile battery: command-line arguments, generated and named, through the real CLI.

Any argument gives exit status 0, or 1 or 2 with one ``error:`` line; never a
traceback.  Generated paths stay inside the test's folder.
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hostile import GOOD_ENV, STABLE, clean, explain, invoke

gamma_text = st.one_of(
    st.text(max_size=12),
    st.builds(lambda t, v: f"{t}={v}", st.sampled_from(["vase", "toy", "VASE", " toy ", "cat", "", "[/bold]", "va=se",
                                                         "\x1b[31m", "vase\x00"]),
              st.one_of(st.sampled_from(["0.2", "1", "1.0000001", "0", "-0.1", "nan", "inf", "1e400", "0x10", "",
                                         "0.2=0.3", "1_0", "٠.٣", "1e-400"]), st.floats().map(repr))),
)
name = st.text(st.characters(blacklist_characters="/\x00", blacklist_categories=("Cs",)), min_size=1, max_size=30) \
    .filter(lambda s: s not in (".", ".."))


@settings(max_examples=60, suppress_health_check=list(HealthCheck), **STABLE)
@given(gammas=st.lists(gamma_text, max_size=3), env=st.one_of(st.just("env.yaml"), st.just("A"), name),
       out=st.one_of(st.just("o"), name), json_name=st.one_of(st.none(), st.just("-"), name))
def test_run_with_generated_arguments_never_tracebacks(tmp_path_factory, monkeypatch, gammas, env, out, json_name):
    folder = tmp_path_factory.mktemp("args")
    monkeypatch.chdir(folder)
    (folder / "env.yaml").write_text(GOOD_ENV)
    args = ["run", "--env", env, "--out", out] + [a for g in gammas for a in ("--gamma", g)]
    if json_name is not None:
        args += ["--json", json_name]
    outcome, result = invoke("arguments: run (hypothesis)", *args)
    assert clean(outcome), explain(outcome, result)


NAMED = [
    (["run", "--gamma", "vase=1.0000001"], 2, "must lie in [0.01, 1] (above 1 the barrier no longer keeps h >= 0); "
                                              "got 1.0000001"),
    (["run", "--gamma", "vase=nan"], 2, "vase"),
    (["run", "--gamma", "[/bold]=0.3"], 2, "no obstacle of type '[/bold]'"),
    (["run", "--gamma", "vase"], 2, "expected TYPE=VALUE"),
    (["run", "--env", "[/bold]"], 2, "[/bold]: no such environment file"),
    (["run", "--env", "x" * 5000], 2, "cannot be used as an environment file (File name too long)"),
    (["run", "--env", ""], 2, "is a folder"),
    (["run", "--env", "~nosuchuser0/e.yaml"], 2, "~nosuchuser0/e.yaml: cannot be used as an environment file"),
    (["interpret", "--model", "~nosuchuser0/m", "x"], 2, "~nosuchuser0/m: cannot be a model folder"),
    (["interpret", "--model", "m" * 5000, "x"], 2, "cannot be a model folder (File name too long)"),
    (["study", "--model", "/" + "m" * 5000, "--users", "3"], 2, "cannot be a model folder (File name too long)"),
    (["interpret", "--update", "[/bold]"], 2, "--update '[/bold]': expected paper, additive, adaptive"),
    (["replay", "nowhere.txt"], 2, "nowhere.txt: no such prompt file"),
    (["replay", "p.txt", "--env", "A", "--env", "nowhere"], 2, "nowhere: no such environment file"),
    (["chat", "--env", "A", "--profile", ""], 2, "is a folder"),
    (["run", "--frobnicate"], 2, "error: chatmpc run: No such option: --frobnicate"),
    (["run", "--gama", "0.3"], 2, "No such option: --gama (Possible options: --gamma)"),
    (["run", "--env"], 2, "error: chatmpc run: Option '--env' requires an argument; see 'chatmpc run --help'"),
    (["nosuch"], 2, "error: chatmpc: No such command 'nosuch'; see 'chatmpc --help'"),
]


@pytest.mark.parametrize("args, code, words", NAMED, ids=[" ".join(a)[:40] for a, _, _ in NAMED])
def test_named_bad_arguments_are_one_line_errors(tmp_path, monkeypatch, args, code, words):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "p.txt").write_text("Separate from the vase.\n")
    outcome, result = invoke("arguments: named", *args)
    assert result.exit_code == code and words in result.stderr, explain(outcome, result)
    assert outcome == "error", explain(outcome, result)


def test_an_abort_inside_a_command_is_interrupted_not_a_crash_of_the_error_handler():
    """typer's Abort (raised by a prompt at Ctrl-C) ends in 'interrupted', exit 130, whichever click typer carries."""
    import typer

    from chatmpc_cli.cli import _OneLineErrors

    app = typer.Typer(cls=_OneLineErrors)

    @app.command()
    def stop() -> None:
        raise typer.Abort()

    @app.command()
    def other() -> None:
        pass

    with pytest.raises(SystemExit) as info:
        typer.main.get_command(app).main(["stop"], standalone_mode=True)
    assert info.value.code == 130
