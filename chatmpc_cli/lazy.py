"""Importing two libraries without the parts ChatMPC never uses, for a faster start.

Measured (CPU seconds on the 2-core machine): ``import cvxpy`` takes 0.97 s, a
third of it for ``scipy.stats``, which cvxpy imports for one function of an
atom ChatMPC never builds (``quantum_rel_entr``'s ``entropy``); ``import
plotext`` takes 0.20 s, 0.16 s of it building plotext's own documentation
browser.  Each is imported here with a stand-in for that part: the stand-in
for ``scipy.stats`` is removed again right after cvxpy is imported, so every
later ``import scipy.stats`` (scikit-learn's, for one) gets the real module,
and ``entropy`` loads it on its first call.  If a library version needs more
of the part than the stand-in offers, the import is simply done again the
usual way.
"""

from __future__ import annotations

import sys
import types


def _forget(prefix: str) -> None:
    for name in [n for n in sys.modules if n == prefix or n.startswith(prefix + ".")]:
        del sys.modules[name]


def _entropy(*args, **kwargs):
    from scipy.stats import entropy    # the real one, on first use

    return entropy(*args, **kwargs)


def import_cvxpy():
    """``import cvxpy`` without importing scipy.stats on the way."""
    if "cvxpy" in sys.modules or "scipy.stats" in sys.modules:
        import cvxpy

        return cvxpy
    stand_in = types.ModuleType("scipy.stats")
    stand_in.entropy = _entropy
    sys.modules["scipy.stats"] = stand_in
    try:
        import cvxpy
    except ImportError:                 # this cvxpy wants more of scipy.stats
        _forget("cvxpy")
        cvxpy = None
    finally:
        if sys.modules.get("scipy.stats") is stand_in:
            del sys.modules["scipy.stats"]
    if cvxpy is None:
        import cvxpy
    return cvxpy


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
