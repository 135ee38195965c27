"""The parameter theta: one barrier rate gamma per obstacle type, and the rules every part shares.

Every gamma of the product lies in [GAMMA_MIN, GAMMA_MAX]: environment files
(``gamma0``), ``--gamma``, ``/set``, profiles and the parameter updater all
check it here.  Above 1 the discrete barrier h(k+1) >= (1 - gamma) h(k) no
longer keeps h >= 0; below GAMMA_MIN the robot would creep along so carefully
that the goal is out of reach within any sensible number of steps.
"""

from __future__ import annotations

import math
import re
from typing import Mapping, Sequence, TypeVar

T = TypeVar("T")

GAMMA_MIN = 0.01
GAMMA_MAX = 1.0
BOUNDS_TEXT = f"[{GAMMA_MIN:g}, {GAMMA_MAX:g}]"
MAX_UPDATE_CONSTANT = 100.0     # d: a ratio above 1 (paper, adaptive) or a step in gamma (additive)


def gamma_problem(value: object) -> str | None:
    """Why ``value`` is not a valid gamma (one line), or None when it is."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return f"must be a number in {BOUNDS_TEXT}; got {value!r}"
    if not math.isfinite(value):
        return f"must be a finite number in {BOUNDS_TEXT}; got {value}"
    if not (GAMMA_MIN <= value <= GAMMA_MAX):
        why = " (above 1 the barrier no longer keeps h >= 0)" if value > GAMMA_MAX else ""
        return f"must lie in {BOUNDS_TEXT}{why}; got {_exact(float(value))}"
    return None


def update_constant_problem(d: object, mode: str = "multiplicative") -> str | None:
    """Why ``d`` is not an update constant for ``mode`` (one line), or None when it is: the rule
    of environment files' ``update_constant`` and of every command's ``--update-constant``."""
    if isinstance(d, bool) or not isinstance(d, (int, float)):
        return f"must be a number; got {d!r}"
    ratio = mode == "multiplicative"
    need = "above 1 (gamma is multiplied or divided by it)" if ratio else "positive (a step in gamma)"
    if not math.isfinite(d) or not (d > (1 if ratio else 0)) or d > MAX_UPDATE_CONSTANT:
        shown = _exact(float(d)) if math.isfinite(d) else str(float(d))
        return f"must be {need} and at most {MAX_UPDATE_CONSTANT:g}; got {shown}"
    return None


def _exact(value: float) -> str:
    """The shortest text that gives back the number (1.0000001, not 1)."""
    text = repr(float(value))
    return text[:-2] if text.endswith(".0") else text


def split_assignment(text: str) -> tuple[str, str]:
    """``"glass table = 0.3"`` -> ``("glass table", "0.3")``: TYPE=VALUE, where the
    type may hold spaces (and '='), the value is what follows the last '='.
    Raises ValueError when there is no '=' or no type."""
    name, sep, value = str(text).rpartition("=")
    name = " ".join(name.split())
    if not sep or not name or not value.strip():
        raise ValueError(f"{text.strip()!r}: expected TYPE=VALUE, for example vase=0.2")
    return name, value.strip()


SEVERAL = "several as TYPE=VALUE separated by spaces or commas, for example vase=0.3 toy=0.2"


def assignments(text: str, types: Sequence[str]) -> list[tuple[str, float]]:
    """``"vase=0.3 toy=0.2"`` or ``"glass table=0.3, toy=0.2"`` -> the (name, value) pairs,
    the names as typed (``match_type`` finds their types).  One ``TYPE=VALUE`` whose type is
    known is read as ``split_assignment`` reads it (a type may hold '='); otherwise each
    value is what follows an '=' up to a space or comma.  ValueError says which part is wrong."""
    text = str(text).strip().rstrip(",").strip()
    name, number = split_assignment(text)
    if text.count("=") == 1 or match_type(name, types) is not None:
        return [(name, _number(number, name, bool(re.search(r"[\s,]", number))))]
    pieces = text.split("=")
    names, numbers = [pieces[0]], []
    for middle in pieces[1:-1]:
        number, rest = (re.split(r"[\s,]+", middle.strip(" ,"), maxsplit=1) + [""])[:2]
        numbers.append(number)
        names.append(rest.strip(" ,"))
    numbers.append(pieces[-1].strip())
    out = []
    for name, number in zip(names, numbers):
        name = " ".join(name.split())
        if not name or not number:
            raise ValueError(f"{name or number or '='!r} is not TYPE=VALUE; give {SEVERAL}")
        out.append((name, _number(number, name, True)))
    return out


def checked_gammas(pairs: Sequence[tuple[str, float]], types: Sequence[str], where: str) -> dict[str, float]:
    """The gammas of ``pairs`` (name, value) by the types they name (``match_type``): each in
    bounds and given once; ValueError says which is not (``where``: "environment A")."""
    values: dict[str, float] = {}
    for name, value in pairs:
        shown = " ".join(str(name).split())
        t = match_type(shown, types)
        if t is None:
            raise ValueError(f"no obstacle of type '{shown[:40]}' in {where}; types are {', '.join(types)}")
        problem = gamma_problem(value) or (f"is given twice ({values[t]:g} and {value:g})" if t in values else None)
        if problem:
            raise ValueError(f"gamma for {t} {problem}")
        values[t] = float(value)
    return values


def _number(text: str, name: str, several: bool) -> float:
    try:
        return parse_number(text)
    except ValueError as exc:
        raise ValueError(f"{name}: {exc}" + (f"; give {SEVERAL}" if several else "")) from None


def parse_number(text: str) -> float:
    """A number as typed (``0.3``, ``1e-2``, ``3E-1``); raises ValueError naming the text."""
    try:
        value = float(text)
    except (TypeError, ValueError):
        raise ValueError(f"{text!r} is not a number") from None
    return value


def match_type(name: str, types: Sequence[str]) -> str | None:
    """The obstacle type ``name`` stands for, whatever its case and spacing; None if none."""
    wanted = " ".join(str(name).split()).casefold()
    for t in types:
        if t.casefold() == wanted:
            return t
    return None


def by_type(mapping: Mapping[str, T], types: Sequence[str]) -> tuple[dict[str, T], list[str]]:
    """``mapping``'s entries keyed by the types they name, whatever their case and spacing
    (``match_type``: ``VASE`` is ``vase``), as ``--gamma`` and ``/set`` read them; the keys
    naming no type come apart, in order.  ValueError when two keys name one type."""
    named: dict[str, T] = {}
    spelled: dict[str, str] = {}
    others: list[str] = []
    for key, value in mapping.items():
        t = match_type(key, types)
        if t is None:
            others.append(key)
        elif t in named:
            raise ValueError(f"{key!r} and {spelled[t]!r} both name type {t!r}; give each type once")
        else:
            named[t], spelled[t] = value, key
    return named, others
