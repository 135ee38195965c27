"""Where outputs may go: checks made before any work, so that a bad path is a
one-line error at once, not a traceback after the episodes ran.

Each function returns why a path cannot be used, in words, or None when it
can.  They look at what is there and, for a folder, create and remove a hidden
probe file, so that a read-only file system, a folder without permission or a
place such as ``/proc`` that accepts no files is found as surely as writing
would find it.
"""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from pathlib import Path

from .files import is_stream, kind

STDOUT = "-"


def folder_problem(path: Path) -> str | None:
    """Why files cannot be written in folder ``path`` (made if missing), or None."""
    path = Path(path)
    long = _long_name(path)
    if long:
        return long
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        if os.path.islink(path):
            return f"is a symbolic link to {os.readlink(path)}, which does not exist"
        return _creatable(path)
    except NotADirectoryError:
        return _under_a_file(path)
    except OSError as exc:
        return _words(exc)
    if not stat.S_ISDIR(mode):
        return f"exists and is {kind(mode)}, not a folder"
    return _probe(path)


def file_problem(path: Path, streams: bool = False) -> str | None:
    """Why ``path`` cannot be written as a file (replaced atomically, or written
    through when ``streams`` and it is a character device or FIFO), or None."""
    path = Path(path)
    long = _long_name(path)
    if long:
        return long
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        return _in_folder(path)
    except NotADirectoryError:
        return _under_a_file(path)
    except OSError as exc:
        return _words(exc)
    if stat.S_ISDIR(mode):
        return "is a folder, not a file"
    if not stat.S_ISREG(mode):
        if streams and is_stream(mode):
            return None if os.access(path, os.W_OK) else "cannot be written (permission denied)"
        what = "regular files, or a character device or FIFO here" if streams else "regular files"
        return f"is {kind(mode)}; ChatMPC writes only {what}"
    if not os.access(path, os.W_OK):
        return "is read-only"
    return _in_folder(path)


def _in_folder(path: Path) -> str | None:
    folder = Path(os.path.realpath(path)).parent
    problem = folder_problem(folder)
    return f"{folder}: {problem}" if problem else None


def _creatable(path: Path) -> str | None:
    """A missing folder can be made if its nearest existing ancestor is a folder we can write in."""
    ancestor = Path(os.path.abspath(path)).parent
    while True:
        try:
            mode = os.stat(ancestor).st_mode
            break
        except FileNotFoundError:
            ancestor = ancestor.parent
        except OSError as exc:
            return _words(exc)
    if not stat.S_ISDIR(mode):
        return f"is under {ancestor}, which is {kind(mode)}, not a folder"
    problem = _probe(ancestor)
    return f"cannot be made: {ancestor} {problem}" if problem else None


def _under_a_file(path: Path) -> str:
    ancestor = Path(os.path.abspath(path)).parent
    while ancestor != ancestor.parent:
        try:
            mode = os.stat(ancestor).st_mode
        except OSError:
            ancestor = ancestor.parent
            continue
        if not stat.S_ISDIR(mode):
            return f"is under {ancestor}, which is {kind(mode)}, not a folder"
        ancestor = ancestor.parent
    return "is under something that is not a folder"


def _probe(folder: Path) -> str | None:
    """Create and remove a hidden file in ``folder``: the surest test that writing will work."""
    try:
        fd, name = tempfile.mkstemp(prefix=".chatmpc-probe-", suffix=".tmp", dir=folder)
    except OSError as exc:
        why = "it accepts no new files" if exc.errno == errno.ENOENT else _why(exc)
        return f"is a folder where files cannot be created ({why})"
    os.close(fd)
    try:
        os.unlink(name)
    except OSError:
        pass
    return None


def _long_name(path: Path) -> str | None:
    for part in Path(path).parts:
        if len(os.fsencode(part)) > 255:
            return f"has a name part of {len(os.fsencode(part))} bytes (a file system allows 255)"
    return None


def _why(exc: OSError) -> str:
    """An OSError as a short phrase ("permission denied", "read-only file system")."""
    if exc.errno in (errno.EACCES, errno.EPERM):
        return "permission denied"
    if exc.errno == errno.EROFS:
        return "read-only file system"
    return (exc.strerror or str(exc)).lower()


def _words(exc: OSError) -> str:
    return f"cannot be used ({_why(exc)})"
