"""Showing text that came from a user or a file on the terminal, safely.

Type names, prompts, file names and notes may hold rich markup ("[/bold]"),
escape sequences (ESC) or other control characters.  ``shown`` makes any such
text inert: control characters become visible escapes (``\\x1b``) and markup is
escaped, so what is printed is exactly what was typed, and nothing typed can
move the cursor, recolour the terminal or break the printing.
"""

from __future__ import annotations

import unicodedata

from rich.markup import escape

MAX_SHOWN = 200


def plain(text: object, limit: int | None = MAX_SHOWN) -> str:
    """``text`` with control and format characters made visible, cut to ``limit`` characters."""
    out = []
    for ch in str(text):
        if ch in "\n\t":
            out.append(" ")
        elif unicodedata.category(ch) in ("Cc", "Cf", "Cs", "Zl", "Zp"):
            code = ord(ch)
            out.append(f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}")
        else:
            out.append(ch)
    text = "".join(out)
    if limit is not None and len(text) > limit:
        text = text[: limit - 1] + "…"
    return text


def shown(text: object, limit: int | None = MAX_SHOWN) -> str:
    """``plain(text)`` escaped for rich markup: safe inside ``console.print("... {shown(x)} ...")``."""
    return escape(plain(text, limit))


def counted(n: int, noun: str) -> str:
    """``1 state``, ``2 states``."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


def metres(value: float) -> str:
    """A clearance in metres, to the millimetre; a hair below zero (an active margin row, to the
    solver's accuracy) reads 0.000, not -0.000."""
    text = f"{value:.3f}"
    return "0.000" if text == "-0.000" else text
