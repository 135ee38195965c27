"""Hostile battery: output paths and special files, through the real command line.

Every output option of every command is checked before any work: a bad path is
one ``error:`` line and exit status 2, nothing run, nothing written.  Writes never
replace anything but a regular file: /dev/null stays a device, a FIFO is written
through or refused, a symlinked profile stays a link.
"""

from __future__ import annotations

import json
import os
import socket
import stat
import subprocess
import sys
import threading

import pytest

from chatmpc_cli.files import clean_stale_temps, write_atomic
from chatmpc_cli.paths import file_problem, folder_problem
from hostile import GOOD_ENV, explain, folder_made_read_only, invoke, spawn

PROMPT = "Separate from the vase.\n"


@pytest.fixture()
def place(tmp_path, monkeypatch):
    """A folder holding one of each kind of thing an output path may meet."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "file").write_text("a file")
    (tmp_path / "folder").mkdir()
    os.mkfifo(tmp_path / "fifo")
    sock = socket.socket(socket.AF_UNIX)
    sock.bind(str(tmp_path / "sock"))
    (tmp_path / "p.txt").write_text(PROMPT)
    (tmp_path / "env.yaml").write_text(GOOD_ENV)
    yield tmp_path
    sock.close()


# (option value, words the error must hold); each is refused before any work
BAD_FOLDERS = [
    ("file", "is a regular file, not a folder"),
    ("file/sub", "which is a regular file, not a folder"),
    ("file/sub/deeper", "which is a regular file, not a folder"),
    ("fifo", "is a FIFO (named pipe), not a folder"),
    ("sock", "is a socket, not a folder"),
    ("/dev/null", "is a character device, not a folder"),
    ("/proc/chatmpc-out", "it accepts no new files"),
    ("/proc/self/chatmpc", "cannot be made"),
    ("x" * 300, "a file system allows 255"),
]
BAD_FILES = [
    ("folder", "is a folder, not a file"),
    ("file/x.json", "which is a regular file, not a folder"),
    ("sock", "is a socket"),
    ("/proc/x.json", "it accepts no new files"),
    ("folder/" + "y" * 300, "a file system allows 255"),
]


def _no_work(outcome, result, place, words):
    assert outcome == "error" and result.exit_code == 2, explain(outcome, result)
    assert words in result.stderr, result.stderr
    assert "Trial" not in result.output and "Episode" not in result.output      # nothing ran
    assert sorted(p.name for p in place.iterdir()) == ["env.yaml", "fifo", "file", "folder", "p.txt", "sock"]
    assert (place / "file").read_text() == "a file"


@pytest.mark.parametrize("value, words", BAD_FOLDERS, ids=[v[:20] for v, _ in BAD_FOLDERS])
@pytest.mark.parametrize("command", ["run", "chat", "replay"])
def test_a_bad_output_folder_is_refused_before_any_work(place, command, value, words):
    args = {"run": ["run", "--env", "env.yaml"], "chat": ["chat", "--env", "env.yaml"],
            "replay": ["replay", "p.txt", "--env", "env.yaml"]}[command]
    outcome, result = invoke(f"paths: {command} --out", *args, "--out", value)
    _no_work(outcome, result, place, words)


@pytest.mark.parametrize("value, words", BAD_FILES, ids=[v[:20] for v, _ in BAD_FILES])
@pytest.mark.parametrize("command", ["run --json", "replay --json", "chat --profile"])
def test_a_bad_output_file_is_refused_before_any_work(place, command, value, words):
    name, option = command.split()
    args = {"run": ["run", "--env", "env.yaml"], "replay": ["replay", "p.txt", "--env", "env.yaml"],
            "chat": ["chat", "--env", "env.yaml"]}[name]
    outcome, result = invoke(f"paths: {command}", *args, "--out", "folder", option, value)
    _no_work(outcome, result, place, words)


@pytest.mark.parametrize("value", ["/dev/null", "fifo", "sock", "folder"])
def test_a_profile_that_is_not_a_regular_file_is_refused_and_left_alone(place, value):
    before = os.stat(value, follow_symlinks=True)
    outcome, result = invoke("paths: chat --profile special", "chat", "--env", "env.yaml", "--out", "folder",
                             "--profile", value)
    _no_work(outcome, result, place, "")
    after = os.stat(value)
    assert stat.S_IFMT(after.st_mode) == stat.S_IFMT(before.st_mode) and after.st_ino == before.st_ino


def test_the_picture_name_taken_by_a_folder_is_refused_before_the_episode(place):
    (place / "o" / "run-T-vase0.2-toy0.4.png").mkdir(parents=True)      # the name the run's γ gives
    outcome, result = invoke("paths: run picture", "run", "--env", "env.yaml", "--out", "o", "--gamma", "vase=0.2")
    assert outcome == "error", explain(outcome, result)
    assert "run-T-vase0.2-toy0.4.png: is a folder" in result.stderr and "Episode" not in result.output


def test_json_to_dev_null_writes_through_and_dev_null_stays_a_device(place):
    before = os.stat("/dev/null")
    outcome, result = invoke("paths: run --json /dev/null", "run", "--env", "env.yaml", "--out", "o",
                             "--json", "/dev/null")
    assert outcome == "accepted", explain(outcome, result)
    after = os.stat("/dev/null")
    assert stat.S_ISCHR(after.st_mode) and (after.st_ino, after.st_rdev) == (before.st_ino, before.st_rdev)
    assert not list(place.glob("**/*.tmp")) and not list((place / "o").glob(".*"))


def test_json_to_dev_full_says_the_disk_is_full_and_keeps_the_picture(place):
    outcome, result = invoke("paths: run --json /dev/full", "run", "--env", "env.yaml", "--out", "o",
                             "--json", "/dev/full")
    assert outcome == "error" and result.exit_code == 1, explain(outcome, result)
    assert "--json /dev/full not written (No space left on device)" in result.stderr
    assert (place / "o" / "run-T-vase0.4-toy0.4.png").exists() and stat.S_ISCHR(os.stat("/dev/full").st_mode)


def test_replay_and_study_json_to_dev_full_name_the_record_exit_1_and_keep_the_work(place):
    """After the work, a record that cannot be written is said as run says it, exit status 1."""
    (place / "p.txt").write_text("/set vase=0.3\n")
    outcome, result = invoke("paths: replay --json /dev/full", "replay", "p.txt", "--env", "env.yaml", "--out", "r",
                             "--json", "/dev/full")
    assert outcome == "error" and result.exit_code == 1, explain(outcome, result)
    assert "--json /dev/full not written (No space left on device); the trials are kept in" in result.stderr
    assert (place / "r" / "replay-progress.jsonl").exists()
    outcome, result = invoke("paths: study --json /dev/full", "study", "--env", "env.yaml", "--users", "2",
                             "--budget", "1", "--oracle", "--update", "paper", "--out", "s", "--json", "/dev/full")
    assert outcome == "error" and result.exit_code == 1, explain(outcome, result)
    assert "--json /dev/full not written (No space left on device); the users are kept in" in result.stderr
    assert len((place / "s" / "users.jsonl").read_text().splitlines()) == 2


def test_json_into_a_fifo_is_written_through_to_its_reader(place):
    got = {}
    reader = threading.Thread(target=lambda: got.setdefault("text", open(place / "fifo").read()))
    reader.start()
    outcome, result = invoke("paths: run --json fifo", "run", "--env", "env.yaml", "--out", "o", "--json", "fifo")
    reader.join(30)
    assert outcome == "accepted", explain(outcome, result)
    assert json.loads(got["text"])["environment"] == "T" and stat.S_ISFIFO(os.stat(place / "fifo").st_mode)


def test_json_into_a_fifo_nobody_reads_is_an_error_not_a_hang(place):
    outcome, result = spawn("paths: run --json fifo without reader", "run", "--env", "env.yaml", "--out", "o",
                            "--json", "fifo", cwd=place, timeout=120)
    assert outcome == "error" and "is a FIFO that no process is reading" in result.stderr, explain(outcome, result)


def test_json_dash_writes_the_record_alone_to_standard_output(place):
    outcome, result = spawn("paths: run --json -", "run", "--env", "env.yaml", "--out", "o", "--json", "-",
                            cwd=place, timeout=120)
    assert outcome == "accepted", explain(outcome, result)
    record = json.loads(result.stdout)                          # stdout is the record and nothing else
    assert record["environment"] == "T" and record["reached_goal"] is True
    assert "goal reached" in result.stderr and "picture:" in result.stderr and "record:" in result.stderr
    assert not (place / "-").exists()


def test_a_symlinked_profile_is_followed_and_stays_a_link(tmp_path):
    real = tmp_path / "store" / "me.json"
    real.parent.mkdir()
    link = tmp_path / "me.json"
    link.symlink_to(real)
    write_atomic(link, '{"first": 1}\n')
    write_atomic(link, '{"second": 2}\n')
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert json.loads(real.read_text()) == {"second": 2} and link.read_text() == real.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["me.json", "store"]
    assert [p.name for p in real.parent.iterdir()] == ["me.json"]


def test_writes_refuse_what_is_not_a_regular_file(tmp_path):
    os.mkfifo(tmp_path / "fifo")
    (tmp_path / "dir").mkdir()
    for target in (tmp_path / "fifo", tmp_path / "dir", "/dev/null"):
        with pytest.raises(OSError, match="replaces only regular files"):
            write_atomic(target, "x")
    assert stat.S_ISFIFO(os.stat(tmp_path / "fifo").st_mode) and stat.S_ISCHR(os.stat("/dev/null").st_mode)


def test_stale_temporary_files_of_dead_processes_are_cleaned(tmp_path):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    pid = int(dead.stdout)
    stale = tmp_path / f".profile.json.{pid}.abcd1234.tmp"
    mine = tmp_path / f".profile.json.{os.getpid()}.efgh5678.tmp"
    other = tmp_path / "notes.tmp"
    for p in (stale, mine, other):
        p.write_text("x")
    assert clean_stale_temps(tmp_path) == [stale]
    assert not stale.exists() and mine.exists() and other.exists()


def test_a_read_only_folder_is_found_before_work(tmp_path, place):
    with folder_made_read_only(place / "ro") as switch:
        switch.read_only()
        assert folder_problem(place / "ro") == "is a folder where files cannot be created " + (
            "(read-only file system)" if os.geteuid() == 0 else "(permission denied)")
        assert "ro: is a folder where files cannot be created" in file_problem(place / "ro" / "r.json")
        assert "cannot be made: " in folder_problem(place / "ro" / "sub")
        for command in (["run", "--env", "env.yaml"], ["replay", "p.txt", "--env", "env.yaml"],
                        ["chat", "--env", "env.yaml"]):
            outcome, result = invoke(f"paths: {command[0]} --out read-only", *command, "--out", "ro")
            assert outcome == "error" and "ro: is a folder where files cannot be created" in result.stderr
            assert "Trial" not in result.output and "Episode" not in result.output


INPUT_CASES = [("/dev/zero", True), ("/dev/urandom", False), ("fifo", True), ("sock", False), ("folder", False),
               ("big.yaml", False), ("/proc/self/mem", False), ("/dev/stdin", False)]


@pytest.mark.parametrize("value, as_process", INPUT_CASES, ids=[v for v, _ in INPUT_CASES])
def test_special_input_files_are_one_line_errors_at_once(place, value, as_process):
    """Devices, FIFOs, sockets, folders and a 2 GiB file as environment, prompt file or
    profile: one line at once, never a hang or a MemoryError (the blocking ones in a
    process of their own, so that a hang would be seen as one)."""
    with open(place / "big.yaml", "wb") as f:
        f.truncate(2 << 30)                                       # sparse
    for category, args in [("inputs: run --env special", ["run", "--env", value]),
                           ("inputs: replay prompts special", ["replay", value, "--env", "env.yaml"]),
                           ("inputs: replay --profile special", ["replay", "p.txt", "--env", "env.yaml",
                                                                 "--profile", value])]:
        if as_process:
            outcome, result = spawn(category, *args, "--out", "o", cwd=place, timeout=60)
            code = getattr(result, "returncode", None)
        else:
            outcome, result = invoke(category, *args, "--out", "o")
            code = result.exit_code
        assert outcome == "error" and code == 2, explain(outcome, result)
        assert "MemoryError" not in result.stderr and not (place / "o").exists()
