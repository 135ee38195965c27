"""Files: writing so that a reader sees the old file or the new one, never a mix;
the temporary files a killed process leaves; standard JSON; file-name slugs.
Reading input files is ``reading.py``'s.

Writes never replace anything but a regular file.  A symlink is followed and its
target replaced (the link stays a link).  A folder, socket or block device is
refused with :class:`NotRegularFile`; a character device (``/dev/null``) or a
FIFO is written through only where the caller says a stream is welcome (the
JSON records), never for profiles, reports or pictures.
"""

from __future__ import annotations

import errno
import json
import math
import os
import re
import stat
import tempfile
import time
from pathlib import Path
from typing import BinaryIO, Callable, Union

Content = Union[str, bytes, Callable[[BinaryIO], object]]

TEMP_SUFFIX = ".tmp"


class NotRegularFile(OSError):
    """A path that ChatMPC will not read or replace as it is (a folder, device, FIFO, socket)."""

    def __init__(self, path: Path | str, what: str):
        super().__init__(errno.EINVAL, what, str(path))
        self.message = f"{path}: {what}"

    def __str__(self) -> str:
        return self.message


def kind(mode: int) -> str:
    """What a file of this mode is, in words ("a FIFO (named pipe)")."""
    for test, name in ((stat.S_ISREG, "a regular file"), (stat.S_ISDIR, "a folder"),
                       (stat.S_ISFIFO, "a FIFO (named pipe)"), (stat.S_ISSOCK, "a socket"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device")):
        if test(mode):
            return name
    return "not a regular file"


def is_stream(mode: int) -> bool:
    """Can a record be written through this file as a stream (``/dev/null``, a FIFO)?"""
    return stat.S_ISCHR(mode) or stat.S_ISFIFO(mode)


def reason(exc: OSError) -> str:
    """An OSError in a few words, without the errno number."""
    if isinstance(exc, NotRegularFile):
        return exc.strerror
    return exc.strerror or str(exc)


# ------------------------------------------------------------------ writing

def write_atomic(path: Path, content: Content, durable: bool = True, streams: bool = False) -> Path:
    """Write ``content`` (text, bytes, or a function writing to a binary file) to
    ``path`` through a temporary file in the same folder renamed over it.

    With ``durable`` the data and the rename are flushed to disk first, so that an
    interruption, even a crash, leaves the old file or the new one.  With
    ``streams`` a character device or FIFO at ``path`` is written through instead;
    otherwise anything but a regular file there raises :class:`NotRegularFile`.
    Returns ``path`` as given.
    """
    path = Path(path)
    try:
        mode = os.stat(path).st_mode
    except (FileNotFoundError, NotADirectoryError):
        mode = None
    if mode is not None and not stat.S_ISREG(mode):
        if streams and is_stream(mode):
            _write_through(path, content, stat.S_ISFIFO(mode))
            return path
        raise NotRegularFile(path, f"is {kind(mode)}; ChatMPC replaces only regular files")
    target = Path(os.path.realpath(path))          # a symlink's target is replaced, the link kept
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.{os.getpid()}.", suffix=TEMP_SUFFIX, dir=target.parent)
    try:
        try:
            os.fchmod(fd, _file_mode(target))
        except OSError:
            pass
        with os.fdopen(fd, "wb") as f:
            _put(f, content)
            if durable:
                f.flush()
                os.fsync(f.fileno())
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    if durable:
        _sync_folder(target.parent)
    return path


def _put(f: BinaryIO, content: Content) -> None:
    if callable(content):
        content(f)
    else:
        f.write(content.encode("utf-8") if isinstance(content, str) else content)


def _write_through(path: Path, content: Content, fifo: bool) -> None:
    """Write into a character device or FIFO as it is (no rename, no truncation).
    A FIFO that no process reads is an error, not a wait."""
    flags = os.O_WRONLY | os.O_NOCTTY | (os.O_NONBLOCK if fifo else 0)
    try:
        fd = os.open(path, flags)
    except OSError as exc:
        if exc.errno == errno.ENXIO:
            raise NotRegularFile(path, "is a FIFO that no process is reading") from None
        raise
    if fifo:
        os.set_blocking(fd, True)
    with os.fdopen(fd, "wb") as f:
        _put(f, content)


def _sync_folder(folder: Path) -> None:
    try:
        dir_fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(dir_fd)
    except OSError:
        pass
    finally:
        os.close(dir_fd)


def _file_mode(path: Path) -> int:
    """Keep an existing file's permissions; a new file gets the usual ones (umask)."""
    try:
        return path.stat().st_mode & 0o777
    except OSError:
        mask = os.umask(0)
        os.umask(mask)
        return 0o666 & ~mask


_TEMP = re.compile(r"^\..+?\.(?:(\d+)\.)?[a-z0-9_]{8}" + re.escape(TEMP_SUFFIX) + "$")
_OLD_TEMP_SECONDS = 600        # a temporary file without a process id, from an older ChatMPC


def clean_stale_temps(folder: Path) -> list[Path]:
    """Remove the temporary files that killed ChatMPC processes left in ``folder``
    (``.<name>.<pid>.<random>.tmp`` whose process is gone); return them."""
    removed = []
    try:
        entries = list(os.scandir(folder))
    except OSError:
        return removed
    for entry in entries:
        match = _TEMP.match(entry.name)
        if not match or not entry.is_file(follow_symlinks=False):
            continue
        pid = match.group(1)
        try:
            stale = not _alive(int(pid)) if pid else time.time() - entry.stat().st_mtime > _OLD_TEMP_SECONDS
            if stale:
                os.unlink(entry.path)
                removed.append(Path(entry.path))
        except OSError:
            pass
    return removed


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return pid > 0
    return True


# ------------------------------------------------------------------ JSON

MAX_NULL_REASONS = 100


def json_text(payload, indent: int | None = 1) -> str:
    """Standard JSON (RFC 8259) of ``payload``: a number that is not finite is
    written as null, and a top-level ``null_reasons`` maps where it was (a JSON
    pointer such as ``/states/3/0``) to what it was (``Infinity``, ``NaN``)."""
    reasons: dict[str, str] = {}
    clean = _finite(payload, "", reasons)
    if reasons and isinstance(clean, dict):
        clean["null_reasons"] = dict(list(reasons.items())[:MAX_NULL_REASONS])
        if len(reasons) > MAX_NULL_REASONS:
            clean["null_reasons"]["..."] = f"{len(reasons) - MAX_NULL_REASONS} more"
    return json.dumps(clean, indent=indent, ensure_ascii=False, allow_nan=False)


def _finite(value, where: str, reasons: dict[str, str]):
    if isinstance(value, dict):
        return {str(k): _finite(v, f"{where}/{k}", reasons) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite(v, f"{where}/{i}", reasons) for i, v in enumerate(value)]
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):      # numpy arrays and scalars
        return _finite(value.tolist(), where, reasons)
    if isinstance(value, float) and not math.isfinite(value):
        reasons[where or "/"] = "NaN" if math.isnan(value) else ("Infinity" if value > 0 else "-Infinity")
        return None
    return value


def slug(name: str) -> str:
    """A file-name-safe form of a name: letters, digits, '-', '_' and '.' kept, the rest '_'."""
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name) or "env"
