"""A replay's progress file: resumed only by the same replay, and a refusal says what differs."""

from __future__ import annotations

import pytest

from chatmpc_cli.progress import Progress, ResumeError, fingerprint


def _header(tmp_path, **changes):
    prompts = tmp_path / "p.txt"
    prompts.write_text("Separate from the vase.\n")
    return {**fingerprint(prompts, [], None, None), "updater": "adaptive", "update_constant": None, **changes}


@pytest.mark.parametrize("changes, words", [
    ({"updater": "paper"}, "other updater"),
    ({"update_constant": 3.0}, "other update constant"),
    ({"theta": {"vase": 0.2}}, "other start θ"),
    ({"updater": "paper", "model": "m"}, "other model, updater"),
])
def test_another_replay_is_refused_naming_what_differs(tmp_path, changes, words):
    path = tmp_path / "replay-progress.jsonl"
    Progress.start(path, _header(tmp_path)).close()
    with pytest.raises(ResumeError, match=f"another replay \\({words}\\)"):
        Progress.resume(path, _header(tmp_path, **changes))
    Progress.resume(path, _header(tmp_path)).close()             # the same replay carries on
