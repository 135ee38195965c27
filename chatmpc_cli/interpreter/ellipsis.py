"""Clauses that leave out their verb ("..., the sofa less", "and the toy too"): what they say of
the clause before them."""

from __future__ import annotations

from .cues import EMPHASIS, FILLER, LESS, SAME_AS_BEFORE
from .words import clause_words


_PLACE = {"near", "by", "past", "beside", "next", "round", "behind", "alongside"}    # "... and near the toy"
# "..., but the llama does": a verb alone says yes to what the clause before said no to
_AUXILIARIES = {"does", "do", "did", "is", "are", "was", "were", "can", "could", "will", "would", "should",
                "has", "have", "had", "must", "may", "might"}
# "hardly" and "barely" are left out: the clause before, read wrongly ("barely needs room"), would
# reverse the one after too
_NOT_MUCH = {"not", "so", "really", "quite", "at", "all", "that", "particularly", "especially", "exactly", "as"}
_NEGATIONS = {"not", "no", "never", "nothing", "none", "neither", "nor", "nobody", "rarely", "seldom"}


def _negated(words: list[str]) -> bool:
    return any(w in _NEGATIONS or w.endswith("n't") for w in words)


def ellipsis(text: str, before: str = "") -> str | None:
    """What a clause that leaves out its verb says of the one before it ("..., the sofa less"):
    "same", "opposite", "less", "more", or None when it is a clause of its own."""
    words = [w for w in clause_words(text) if w.isalpha() or "'" in w]
    content = [w for w in words if w not in FILLER and w not in EMPHASIS and w not in _PLACE]
    if set(content) & {"neither", "nor"} and all(w in ("neither", "nor") or w in _AUXILIARIES for w in content):
        return "same"        # "..., and neither does the baker", "nor is the mixer"
    verb_alone = not content and any(w in _AUXILIARIES for w in words)
    if verb_alone and not set(words) & SAME_AS_BEFORE and _negated(clause_words(before)):
        return "opposite"    # "the zookeeper doesn't need much room, but the llama does"
    if not content or all(w in SAME_AS_BEFORE for w in content):
        return "same"        # "..., and from the sofa", "and near the toy", "the cat most of all", "the toy too"
    if all(w in ("less", "fewer") for w in content):
        return "less"
    if "not" in content and all(w in _NOT_MUCH for w in content):
        return "opposite"    # "salad bar is ok to pass close, the stewards not so much"
    if all(w == "more" for w in content):
        return "more"
    if all(w in ("not", "no") for w in content):
        return "opposite"
    return None


def comparative(text: str) -> str | None:
    """"less" or "more" when the clause asks for less or more of something."""
    words = set(clause_words(text))
    if words & LESS:
        return "less"
    return "more" if "more" in words else None
