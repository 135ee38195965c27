"""Reading ChatMPC's input: a regular file within a size limit, and the one rule
for line ends (prompt files, standard input).

A read never blocks on a device or FIFO nor reads more than its limit: anything
but a regular file, or a larger one, raises :class:`files.NotRegularFile`.
"""

from __future__ import annotations

import io
import os
import re
import stat
from pathlib import Path
from typing import BinaryIO, Iterator

from .files import NotRegularFile, kind

MAX_LINE_BYTES = 64 * 1024          # a prompt is at most 10,000 characters


def read_input(path: Path, limit: int, what: str = "a file") -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes; anything else (a
    device, FIFO, socket, folder, a larger file) raises NotRegularFile at once,
    without blocking or reading more than ``limit`` bytes.  Other problems raise
    OSError."""
    path = Path(path)
    mode = os.stat(path).st_mode            # never open a device just to look at it
    if not stat.S_ISREG(mode):
        raise NotRegularFile(path, f"is {kind(mode)}, not a regular file")
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_NOCTTY)
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise NotRegularFile(path, f"is {kind(st.st_mode)}, not a regular file")
        too_big = NotRegularFile(path, f"is larger than {what} may be ({_size(limit)})")
        if st.st_size > limit:
            raise too_big
        chunks, total = [], 0
        while total <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
        if total > limit:
            raise too_big
        return b"".join(chunks)
    finally:
        os.close(fd)


def _size(n: int) -> str:
    return f"{n // (1 << 20)} MiB" if n >= 1 << 20 else f"{n // 1024} KiB"


_LINE_END = re.compile(rb"\r\n|\r|\n")


def iter_lines(stream: BinaryIO, max_bytes: int = MAX_LINE_BYTES) -> Iterator[bytes | None]:
    """The lines of a byte stream, without their ends, as they arrive.

    The one rule for line ends in ChatMPC's text input (prompt files, standard
    input): a line ends at LF, CR LF or a lone CR, as in text files from any
    system.  Nothing else ends a line: U+2028, NEL or a form feed are characters
    of the line (which a prompt then refuses as control characters, naming the
    line).  A line longer than ``max_bytes`` is skipped and given as None.
    """
    read = getattr(stream, "read1", stream.read)
    pending, after_cr, overlong = b"", False, False
    while True:
        chunk = read(1 << 16)
        if not chunk:
            break
        if after_cr and chunk.startswith(b"\n"):
            chunk = chunk[1:]
        after_cr = chunk.endswith(b"\r")
        parts = _LINE_END.split(pending + chunk)
        pending = parts.pop()
        for part in parts:
            yield None if overlong or len(part) > max_bytes else part
            overlong = False
        if len(pending) > max_bytes:
            pending, overlong = b"", True
    if pending or overlong:
        yield None if overlong else pending


def split_lines(data: bytes, max_bytes: int = MAX_LINE_BYTES) -> list[bytes | None]:
    """``iter_lines`` of bytes already read."""
    return list(iter_lines(io.BytesIO(data), max_bytes))

