"""Hostile battery: profiles, generated and named.

Whatever a profile holds, opening it resumes it, moves it aside (unreadable) or
refuses it (another version, other types, not a regular file), in one line; a
resumed session can then undo, reset, set and save without an error of any
other kind, and what it saves is standard JSON it can read back.
"""

from __future__ import annotations

import copy
import json
import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.profile import ProfileError, read_profile
from chatmpc_cli.changes import SessionError
from chatmpc_cli.session import open_session
from hostile import STABLE, explain, invoke, record

ENV_A = load_environment("A")
ENTRY = {"index": 2, "kind": "prompt", "environment": "A", "prompt": "Separate from the vase.",
         "marker": {"vase": -1, "toy": 0}, "note": "vase: keep further away", "time": "2026-01-01T00:00:00+00:00",
         "gamma_before": {"vase": 0.4, "toy": 0.4}, "gamma_after": {"vase": 0.2, "toy": 0.4}, "changed": True,
         "trial": {"trial": 2, "environment": "A", "gamma": {"vase": 0.2, "toy": 0.4}}}
GOOD = {"format": 1, "created": "2026-01-01T00:00:00+00:00", "environment": "A",
        "theta": {"vase": 0.2, "toy": 0.4}, "gamma0": {"vase": 0.4, "toy": 0.4},
        "history": [{"index": 1, "kind": "start", "environment": "A", "gamma_before": {"vase": 0.4, "toy": 0.4},
                     "gamma_after": {"vase": 0.4, "toy": 0.4}}, ENTRY]}
FIELDS = [("format",), ("theta",), ("theta", "vase"), ("gamma0",), ("gamma0", "toy"), ("history",),
          ("history", 1), ("history", 1, "kind"), ("history", 1, "index"), ("history", 1, "gamma_before"),
          ("history", 1, "gamma_before", "vase"), ("history", 1, "gamma_after"), ("history", 1, "marker"),
          ("history", 1, "marker", "vase"), ("history", 1, "undone"), ("history", 1, "trial"),
          ("history", 1, "undoes"), ("history", 1, "prompt"), ("created",), ("environment",)]

json_value = st.recursive(
    st.one_of(st.none(), st.booleans(), st.integers(min_value=-10**30, max_value=10**30),
              st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([0, 1, -1, 0.005, 1e-300, 2, 1.0000001]),
              st.text(max_size=10), st.sampled_from(["[/bold]", "\x1b[2J", "prompt", "undo", "set", "env"])),
    lambda inner: st.one_of(st.lists(inner, max_size=4), st.dictionaries(st.sampled_from(["vase", "toy", "cat", ""]),
                                                                         inner, max_size=3)),
    max_leaves=10,
)


def _put(where, value):
    data = copy.deepcopy(GOOD)
    node = data
    for key in where[:-1]:
        node = node[key]
    node[where[-1]] = value
    return data


def _exercise(path, category: str) -> None:
    """Open the profile as the chat does; if it is resumed, undo everything, reset, set and save."""
    before = path.read_bytes()
    try:
        session, remarks = open_session(ENV_A, path, out=path.parent)
    except ProfileError as exc:
        assert exc.action == "refuse" and "\n" not in str(exc) and str(path) in str(exc)
        assert path.read_bytes() == before                                   # refused: left as it was
        record(category, "error")
        return
    backups = list(path.parent.glob(path.name + ".bak-*"))
    if backups:                                                              # unreadable: moved aside, kept
        assert [b.read_bytes() for b in backups] == [before] and "moved it to" in remarks[0]
    while True:
        try:
            session.undo()
        except SessionError:
            break
    session.reset()
    session.set_gamma("vase", 0.3)
    session.save()
    saved = path.read_text(encoding="utf-8")
    json.loads(saved, parse_constant=lambda c: pytest.fail(f"non-standard JSON {c}"))
    assert read_profile(path).theta["vase"] == 0.3
    record(category, "moved aside" if backups else "accepted")


@settings(max_examples=200, suppress_health_check=list(HealthCheck), **STABLE)
@given(where=st.sampled_from(FIELDS), value=json_value)
def test_a_field_replaced_by_anything_is_resumed_moved_aside_or_refused(tmp_path_factory, where, value):
    path = tmp_path_factory.mktemp("profile") / "p.json"
    path.write_text(json.dumps(_put(where, value)), encoding="utf-8")          # NaN and Infinity as Python writes them
    _exercise(path, "profiles: a field replaced (hypothesis)")


@settings(max_examples=150, suppress_health_check=list(HealthCheck), **STABLE)
@given(at=st.integers(0, 400), cut=st.integers(0, 6), junk=st.binary(max_size=8))
def test_bytes_spliced_into_a_profile_are_resumed_moved_aside_or_refused(tmp_path_factory, at, cut, junk):
    raw = json.dumps(GOOD).encode()
    path = tmp_path_factory.mktemp("profile") / "p.json"
    path.write_bytes(raw[:at] + junk + raw[at + cut:])
    _exercise(path, "profiles: bytes spliced in (hypothesis)")


NAMED = {
    "UTF-8 BOM": ("\ufeff" + json.dumps(GOOD)).encode(),
    "nested 100000 deep": b'{"format": 1, "theta": ' + b"[" * 100_000 + b"]" * 100_000 + b"}",
    "integer of 5000 digits": b'{"format": 1, "theta": {"vase": ' + b"9" * 5000 + b"}}",
    "NaN gamma": b'{"format": 1, "theta": {"vase": NaN, "toy": 0.4}}',
    "Infinity gamma": b'{"format": 1, "theta": {"vase": Infinity, "toy": 0.4}}',
    "markup type": json.dumps({**GOOD, "theta": {"vase": 0.2, "toy": 0.4, "[/bold]\x1b[2J": 0.5}}).encode(),
    "undo over a malformed entry": json.dumps(_put(("history", 1, "gamma_before"), {"vase": "x"})).encode(),
    "undo of an entry for other types": json.dumps(_put(("history", 1, "gamma_before"), {"cat": 0.5})).encode(),
    "gamma below the minimum": json.dumps(_put(("theta", "vase"), 0.001)).encode(),
    "format 2": json.dumps(_put(("format",), 2)).encode(),
    "other types": json.dumps({**GOOD, "theta": {"cat": 0.2}, "gamma0": {"cat": 0.4}, "history": []}).encode(),
    "not UTF-8": json.dumps(GOOD).encode().replace(b"Separate", b"S\xe9parate"),
}


@pytest.mark.parametrize("name", list(NAMED))
def test_named_hostile_profiles(tmp_path, name):
    path = tmp_path / "p.json"
    path.write_bytes(NAMED[name])
    _exercise(path, "profiles: named")
    if name == "UTF-8 BOM":
        assert not list(tmp_path.glob("*.bak-*"))                            # resumed, not set aside


def test_a_profile_larger_than_the_limit_is_refused_not_read(tmp_path):
    path = tmp_path / "p.json"
    with open(path, "wb") as f:
        f.truncate(200 << 20)                                                 # sparse
    with pytest.raises(ProfileError, match="is larger than a profile may be") as info:
        read_profile(path)
    assert info.value.action == "refuse" and os.path.getsize(path) == 200 << 20


@pytest.mark.slow
def test_a_profile_with_a_bom_resumes_in_the_chat(tmp_path):
    path = tmp_path / "p.json"
    path.write_bytes(NAMED["UTF-8 BOM"])
    outcome, result = invoke("profiles: through chat", "chat", "--env", "A", "--profile", path, "--out", tmp_path / "o",
                             input="/gamma\n")
    assert outcome == "accepted", explain(outcome, result)
    assert "resumed profile" in result.output and "θ in A: vase=0.2  toy=0.4" in result.output
    assert not list(tmp_path.glob("*.bak-*")) and read_profile(path).history[-1].kind == "start"


def test_a_corrupt_symlinked_profile_is_moved_aside_at_its_target_and_the_link_kept(tmp_path):
    real = tmp_path / "store" / "me.json"
    real.parent.mkdir()
    real.write_text("{broken")
    link = tmp_path / "me.json"
    link.symlink_to(real)
    session, remarks = open_session(ENV_A, link, out=tmp_path)
    session.set_gamma("vase", 0.3)
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert [p.read_text() for p in real.parent.glob("me.json.bak-*")] == ["{broken"]
    assert read_profile(real).theta["vase"] == 0.3 and "moved it to" in remarks[0]
    record("profiles: named", "moved aside")
