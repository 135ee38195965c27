"""Where the data folders shipped with ChatMPC live.

In an installed wheel ``environments/`` and ``prompts/`` sit inside the package;
in a source checkout (or an editable install) they sit at the repository top.
"""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def data_path(name: str) -> Path:
    """Folder ``name`` (``environments`` or ``prompts``) of the installed package."""
    for candidate in (_PACKAGE / name, _PACKAGE.parent / name):
        if candidate.is_dir():
            return candidate
    return _PACKAGE / name
