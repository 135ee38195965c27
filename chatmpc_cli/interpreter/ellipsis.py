"""Clauses that leave out their verb ("..., the sofa less", "and the toy too"): what they say of
the clause before them."""

from __future__ import annotations

from .cues import EMPHASIS, FILLER, LESS, SAME_AS_BEFORE
from .polarity import _words


_PLACE = {"near", "by", "past", "beside", "next", "round", "behind", "alongside"}    # "... and near the toy"


def ellipsis(text: str) -> str | None:
    """What a clause that leaves out its verb says of the one before it ("..., the sofa less"):
    "same", "opposite", "less", "more", or None when it is a clause of its own."""
    words = [w for w in _words(text) if w.isalpha() or "'" in w]
    content = [w for w in words if w not in FILLER and w not in EMPHASIS and w not in _PLACE]
    if not content or all(w in SAME_AS_BEFORE for w in content):
        return "same"        # "..., and from the sofa", "and near the toy", "the cat most of all", "the toy too"
    if all(w in ("less", "fewer") for w in content):
        return "less"
    if all(w == "more" for w in content):
        return "more"
    if all(w in ("not", "no") for w in content):
        return "opposite"
    return None


def comparative(text: str) -> str | None:
    """"less" or "more" when the clause asks for less or more of something."""
    words = set(_words(text))
    if words & LESS:
        return "less"
    return "more" if "more" in words else None
