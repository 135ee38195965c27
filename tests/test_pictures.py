"""The pictures: readable as trials pile up, bounded whatever the file says, and drawn off the
interactive path by a worker that writes every picture not superseded and the last ones at exit."""

from __future__ import annotations

import dataclasses
import itertools
import math
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from chatmpc_cli import drawing
from chatmpc_cli.drawing import TrialDrawing, legend_texts
from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.episode import run_episode
from chatmpc_cli.pictures import PictureJob, PictureWorker, drawing_of, picture_paths
from chatmpc_cli.session import Session

ROOT = Path(__file__).resolve().parents[1]
SEVEN = ROOT / "tests" / "data" / "seven_types.yaml"


def described(path) -> str:
    from PIL import Image

    with Image.open(path) as image:
        return image.info.get("Description", "")


def size(path) -> tuple[int, int]:
    from PIL import Image

    with Image.open(path) as image:
        return image.size


def rgb(colour: str):
    return tuple(int(colour[i:i + 2], 16) for i in (1, 3, 5))


@pytest.fixture(scope="module")
def env_a():
    return load_environment("A")


@pytest.fixture(scope="module")
def seven():
    return load_environment(SEVEN)


def trials_of(env, gammas, prompts=None):
    """Real episodes, one per gamma, as the pictures draw them."""
    out = []
    for i, gamma in enumerate(gammas, 1):
        prompt = prompts[i - 1] if prompts else None
        out.append(drawing_of(i, f"Trial {i}", run_episode(env, gamma), prompt))
    return drawing.mark_identical(out)


# ------------------------------------------------------------------ what the pictures say


def test_colours_stay_distinct_for_any_number_of_trials_and_types():
    trials = [drawing.trial_colour(n) for n in range(1, 101)]
    types = [drawing.type_colour(i) for i in range(100)]
    assert len(set(trials)) == 100 and len(set(types)) == 100      # 8 colours repeated before
    # the trials drawn in colour at once are far apart; each is the same in every picture
    for start in range(1, 93):
        window = trials[start - 1:start - 1 + drawing.COLOURED_TRIALS]
        assert min(math.dist(rgb(a), rgb(b)) for a, b in itertools.combinations(window, 2)) > 40
    assert drawing.trial_colour(3) == drawing.trial_colour(3)
    # obstacle fills stay pale, trial lines dark enough to read on white
    assert all(sum(rgb(c)) / 3 > 170 for c in types) and all(sum(rgb(c)) / 3 < 160 for c in trials)


def test_the_newest_trials_in_colour_older_ones_grey_and_summarized(env_a):
    ds = [dataclasses.replace(d, number=n, name=f"Trial {n}")
          for n, d in enumerate(trials_of(env_a, [{"vase": 0.4}]) * 20, 1)]
    shades = drawing.colours(ds)
    assert shades[:12] == [drawing.OLD_TRIAL] * 12 and drawing.OLD_TRIAL not in shades[12:]
    assert drawing.older_summary(ds) == "Trials 1–12 (earlier, in grey)"
    assert drawing.older_summary(ds[:8]) is None


def test_a_trial_identical_to_an_earlier_one_says_so(env_a):
    ds = trials_of(env_a, [{"vase": 0.4}, {"vase": 0.2}, {"vase": 0.4}, {"vase": 0.2}])
    assert [d.same_as for d in ds] == [None, None, 1, 2]
    texts = legend_texts(ds)
    assert texts[2].startswith("Trial 3 = Trial 1") and texts[3].startswith("Trial 4 = Trial 2")


def test_legend_names_gamma_prompt_and_what_went_wrong(env_a, seven):
    (d,) = trials_of(env_a, [{"vase": 0.2}], ["Separate from the vase."])
    bad = dataclasses.replace(d, reached_goal=False, softened=(3, 4))
    (text,) = legend_texts([bad])
    assert text.startswith("Trial 1 · γ vase 0.2, toy 0.4")
    for words in ("goal not reached", "barrier softened at 2 steps", "“Separate from the vase.”"):
        assert words in text.replace("\n   ", " ")
    # with many types, a trial says which gammas changed since the one before
    ds = trials_of(seven, [{}, {"cat": 0.1}])
    assert legend_texts(ds)[1].startswith("Trial 2 · γ cat 0.4 → 0.1")
    long = dataclasses.replace(d, prompt="Please keep well away from the vase, it is fragile and old " * 3)
    assert all(len(line) <= drawing.LEGEND_WIDTH for line in legend_texts([long])[0].splitlines())


def test_the_map_marks_misses_and_softened_steps_and_keeps_its_size_as_the_legend_grows(env_a, seven):
    from chatmpc_cli.render import map_figure

    (one,) = trials_of(env_a, [{}])
    bad = dataclasses.replace(one, reached_goal=False, softened=(2,))
    many = [dataclasses.replace(bad, number=n, name=f"Trial {n}", prompt="Keep away from the vase, please " * 4)
            for n in range(1, 21)]
    sizes = []
    for env, ds in ((env_a, [one]), (env_a, many), (seven, trials_of(seven, [{}, {"cat": 0.1}, {"sofa": 0.9}]))):
        fig = map_figure(env, ds)
        fig.draw_without_rendering()
        ax = fig.axes[0]
        box = ax.get_window_extent()
        sizes.append((round(box.width), round(box.height)))
        texts = [t.get_text() for legend in ax.findobj(lambda a: type(a).__name__ == "Legend")
                 for t in legend.get_texts()]
        if ds is many:
            lines = ax.get_lines()
            paths = [line for line in lines if line.get_label().startswith(("Trial 20", "Trial 19"))]
            current, before = sorted(paths, key=lambda line: line.get_label(), reverse=True)
            assert current.get_zorder() > before.get_zorder() and current.get_linewidth() > before.get_linewidth()
            assert current.get_alpha() == 1.0 > before.get_alpha()          # on top, thick; earlier ones lighter
            assert "goal not reached" in texts and any(t.startswith("barrier softened") for t in texts)
            assert "Trials 1–12 (earlier, in grey)" in texts and sum(t.startswith("Trial ") for t in texts) == 8
        if env is seven:
            assert ax.get_title() == "Living room"
            _check_labels_off_the_circles(fig, ax, env)
        import matplotlib.pyplot as plt

        plt.close(fig)
    assert sizes[0] == sizes[1] == sizes[2]          # the legend sits below and never squeezes the map


def _check_labels_off_the_circles(fig, ax, env):
    labels = [t for t in ax.texts if t.get_text() in env.types]
    assert len(labels) == len(env.obstacles)
    renderer = fig.canvas.get_renderer()
    for text, o in zip(labels, env.obstacles):
        box = text.get_window_extent(renderer).transformed(ax.transData.inverted())
        assert box.y0 >= o.position[1] + o.margin - 1e-9, o.type        # above its circle, not on its edge


def test_the_clearance_plot_names_gamma_and_prompt_per_trial(env_a, tmp_path):
    from chatmpc_cli.render_clearance import clearance_figure

    ds = trials_of(env_a, [{}, {"vase": 0.2}], [None, "Separate from the vase."])
    fig = clearance_figure(env_a, ds)
    texts = [t.get_text() for t in fig.axes[-1].get_legend().get_texts()]
    assert texts[0].startswith("Trial 1 · γ vase 0.4, toy 0.4")
    assert texts[1].startswith("Trial 2 · γ vase 0.2, toy 0.4") and "“Separate from the vase.”" in texts[1]
    assert [a.get_title(loc="left") for a in fig.axes] == ["vase (at (-1, -3))", "toy (at (-3, -1))"]
    assert fig._suptitle.get_text().startswith("Environment A: clearance")


def test_pictures_stay_bounded_whatever_the_file_says(tmp_path):
    """1000 obstacles of 1000 types, a goal tolerance of 1e300, positions of 1e300: a picture of
    bounded size, drawn in bounded time (a hang fails the subprocess's timeout)."""
    code = textwrap.dedent(
        f"""
        import dataclasses, numpy as np
        from pathlib import Path
        from chatmpc_cli.environment import ControllerConfig, Environment, Obstacle
        from chatmpc_cli.drawing import TrialDrawing
        from chatmpc_cli.pictures import PictureJob, draw
        rng = np.random.default_rng(0)
        obstacles = tuple(Obstacle(f"type {{i}} " + "x" * 200, tuple(rng.uniform(-50, 50, 2)), 0.3)
                          for i in range(1000))
        env = Environment("clutter", (-60.0, -60.0, 0.0, 0.0), (60.0, 60.0), obstacles,
                          ControllerConfig(goal_tolerance=1e300), {{o.type: 0.4 for o in obstacles}},
                          {{o.type: 2.0 for o in obstacles}})
        p = np.linspace([-60, -60], [60, 60], 51)
        c = np.stack([np.linalg.norm(p - o.position, axis=1) - o.margin for o in obstacles], axis=1)
        base = TrialDrawing(1, "Trial 1", dict(env.gamma0), "x" * 100000, p, c, False, tuple(range(1, 51)))
        wild = dataclasses.replace(base, number=2, name="Trial 2", positions=np.full((51, 2), 1e300),
                                   clearance=np.full((51, 1000), 1e300))
        out = Path({str(tmp_path)!r})
        draw(PictureJob("k", env, (base, wild), {{"map": str(out / "map.png"), "clearance": str(out / "c.png")}}))
        """
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg"}
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, env=env)
    assert result.returncode == 0, result.stderr[-3000:]
    for name in ("map.png", "c.png"):
        width, height = size(tmp_path / name)
        assert width * height < 4_000_000, (name, width, height)       # not 1.9 gigapixels


# ------------------------------------------------------------------ the worker


def job(env, ds, folder, key="map"):
    paths = picture_paths(folder, env)
    return PictureJob(str(folder / key), env, tuple(ds), {k: str(p) for k, p in paths.items()})


def test_the_worker_writes_every_picture_not_superseded_and_the_newest_at_close(env_a, tmp_path):
    ds = trials_of(env_a, [{"vase": g} for g in (0.4, 0.2, 0.1, 0.8, 1.0, 0.3)])
    worker = PictureWorker()
    try:
        numbers = [worker.submit(job(env_a, ds[:k], tmp_path)) for k in range(1, 7)]
        assert worker.alive and worker.pid != os.getpid()
        assert worker.flush(120)
        states = [worker.records[n].state for n in numbers]
        assert states[-1] == "done" and set(states) <= {"done", "skipped"}
        assert described(tmp_path / "map-A.png") == "trials: 1,2,3,4,5,6"
        assert described(tmp_path / "clearance-A.png") == "trials: 1,2,3,4,5,6"
        # one more, with nothing after it: drawn, never skipped
        last = worker.submit(job(env_a, ds[:2], tmp_path))
        process = worker._process
        assert worker.close(120)
        assert worker.records[last].state == "done" and process.poll() is not None
    finally:
        worker.close(5)
    assert described(tmp_path / "map-A.png") == "trials: 1,2"
    assert not list(tmp_path.glob(".*.tmp"))


def test_a_worker_that_dies_is_replaced_by_a_thread_and_nothing_is_lost(env_a, tmp_path):
    ds = trials_of(env_a, [{}, {"vase": 0.2}])
    worker = PictureWorker()
    try:
        first = worker.submit(job(env_a, ds[:1], tmp_path))
        assert worker.flush(120) and worker.records[first].by == "worker"
        os.kill(worker.pid, signal.SIGKILL)
        worker._process.wait(10)
        second = worker.submit(job(env_a, ds, tmp_path))
        assert worker.flush(120)
        assert worker.records[second].state == "done" and worker.records[second].by == "thread"
    finally:
        worker.close(30)
    assert described(tmp_path / "map-A.png") == "trials: 1,2"


def test_a_picture_that_cannot_be_drawn_is_reported_and_the_others_still_come(env_a, tmp_path):
    ds = trials_of(env_a, [{}])
    blocked = tmp_path / "file"
    blocked.write_text("not a folder")
    worker = PictureWorker()
    try:
        bad = worker.submit(job(env_a, ds, blocked, key="bad"))     # its folder is a file
        good = worker.submit(job(env_a, ds, tmp_path, key="good"))
        assert worker.close(120)
    finally:
        worker.close(5)
    assert worker.records[bad].state == "failed" and worker.problems and "map-A.png" in worker.problems[0]
    assert worker.records[good].state == "done" and described(tmp_path / "map-A.png") == "trials: 1"


def test_a_chat_session_draws_off_the_path_and_writes_every_trial_at_close(env_a, tmp_path):
    s = Session(env_a, out=tmp_path / "pics", parallel_pictures=True)
    s.run_trial()
    for value in (0.2, 0.1, 0.3):
        s.set_gamma("vase", value)
        trial = s.run_trial()
        assert trial.pictures["map"] == str(tmp_path / "pics" / "map-A.png")
    worker = s.picture_worker
    assert s.close(120) and s.picture_worker is None
    numbers = sorted(worker.records)
    assert worker.records[numbers[-1]].state == "done"
    assert all(worker.records[n].state in ("done", "skipped") for n in numbers)
    assert described(tmp_path / "pics" / "map-A.png") == "trials: 1,2,3,4"
    assert described(tmp_path / "pics" / "clearance-A.png") == "trials: 1,2,3,4"


# ------------------------------------------------------------------ the terminal preview


def test_the_preview_is_a_small_map_of_the_newest_trials(env_a, seven):
    from chatmpc_cli import preview

    ds = trials_of(env_a, [{}, {"vase": 0.2}, {"toy": 0.8}, {"vase": 0.1}])
    text = preview.render(env_a, ds, width=80, colour=False)
    lines = text.splitlines()
    assert "\x1b" not in text and any("\u2801" <= ch <= "\u28ff" for ch in text)      # braille dots
    assert max(len(line) for line in lines) <= 80 and len(lines) <= preview.HEIGHT + 8
    assert "Trial 4 (now)" in lines[-1] and "Trial 2" in lines[-1] and "Trial 1" not in lines[-1]
    assert "S start, G goal" in lines[-1] and "vase, toy" in lines[-1]
    coloured = preview.render(seven, trials_of(seven, [{}]), width=80)
    assert "\x1b[38;2;" in coloured and "Trial 1 (now)" in coloured


def test_the_preview_stays_small_for_a_thousand_obstacles():
    from chatmpc_cli import preview
    from chatmpc_cli.environment import Environment, Obstacle

    rng = np.random.default_rng(1)
    obstacles = tuple(Obstacle(f"t{i}", tuple(rng.uniform(-50, 50, 2)), 0.3) for i in range(1000))
    env = Environment("clutter", (-60.0, -60.0, 0.0, 0.0), (60.0, 60.0), obstacles)
    d = TrialDrawing(1, "Trial 1", {}, None, np.linspace([-60, -60], [60, 60], 51), np.zeros((51, 1000)), True, ())
    text = preview.render(env, [d], width=100, colour=False)
    assert len(text.splitlines()) <= preview.HEIGHT + 8 and "..." in text.splitlines()[-1]
