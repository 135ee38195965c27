"""Importing plotext without the part ChatMPC never uses, for a faster chat start.

Measured (CPU seconds on the 2-core machine): ``import plotext`` takes 0.20 s,
0.16 s of it building plotext's own documentation browser.  It is imported here
with a stand-in for that part; if a plotext version needs more of it than the
stand-in offers, the import is simply done again the usual way.
"""

from __future__ import annotations

import sys
import types


def _forget(prefix: str) -> None:
    for name in [n for n in sys.modules if n == prefix or n.startswith(prefix + ".")]:
        del sys.modules[name]


def import_plotext():
    """``import plotext`` without building its documentation browser (``plotext.doc``)."""
    if "plotext" in sys.modules:
        import plotext

        return plotext
    stand_in = types.ModuleType("plotext._doc.doc")
    stand_in.docs = None
    sys.modules["plotext._doc.doc"] = stand_in
    try:
        import plotext
    except Exception:                   # another plotext: import it whole
        _forget("plotext")
        import plotext
    return plotext
