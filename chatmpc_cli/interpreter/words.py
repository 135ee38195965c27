"""The direction of one word in its place in a clause: *far* points away, *close* closer, a state
word said of the type ("is switched off") by its state, a care, frailty or sturdiness word by what
it says of the thing, and the few places where a direction word points nowhere ("room" after "the
living", "near" as a place, "back home").  The polarity layer (``polarity.py``) reads clauses with it.
"""

from __future__ import annotations

import re

from .cues import AWAY, CARE, CARELESS, CLOSER, CONTACT, COPULA, DISPOSE, FRAIL, FRAIL_VERBS, LOCATIVE, NOT_SPACE, PREDICATE_END, STATE, STATE_BETWEEN, STURDY, TOWARDS
from .idioms import plain

def _towards(word: str) -> bool:
    """A word of going somewhere, or of degree, before "near" ("wandering near", "so near")."""
    return any(form in TOWARDS for form in (word, word[:-3], word[:-2], word[:-1]))


_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?|[,;:.!?]")


def clause_words(text: str) -> list[str]:
    text = plain(text)
    text = re.sub(r"\b(\w+)n't\b", r"\1 not", text)
    return _WORD.findall(text)


def _state(words: list[str], k: int) -> int:
    """The sign of a state word said of the type ("is switched off" +1, "is running" -1), else 0."""
    w = words[k]
    if w not in STATE or (w in ("on", "off") and (words[k + 1] if k + 1 < len(words) else "") not in PREDICATE_END):
        return 0
    j = k - 1
    while j >= 0 and words[j] in STATE_BETWEEN | {"not"}:
        j -= 1
    return STATE[w] if j >= 0 and (words[j] in COPULA or words[j].endswith("'s")) else 0


def word_direction(words: list[str], k: int) -> int:
    """The direction of words[k] on its own (0 for none)."""
    w = words[k]
    if w in STATE:
        return _state(words, k)
    nxt = words[k + 1] if k + 1 < len(words) else ""
    if w == "far" and nxt in ("too", "more", "less", "better", "worse"):
        return 0
    if w == "fine":
        return +1 if k > 0 and words[k - 1] in ("too", "so", "that", "very") else 0
    prev = words[k - 1] if k > 0 else ""
    if w == "room" and prev in NOT_SPACE:
        return 0
    if w in CONTACT and prev in ("the", "a", "slightest", "any", "one", "light"):
        return 0
    if w in LOCATIVE and not _towards(prev):
        return 0     # "slow down near it", "it is near the door": a place, not a way to go
    if w in FRAIL_VERBS and (words[0] in ("do", "never", "please", "not") or _ordered_not(words, k)):
        return +1    # "don't scratch it", "you mustn't wake him": an order about contact, not what it is like
    if w == "away" and any(v in DISPOSE for v in words[max(0, k - 3):k]):
        return 0     # "we throw them away anyway": what happens to it, not a distance
    if w == "way" and prev == "your" and k > 1 and words[k - 2] == "of":
        return -1    # "out of your way"
    if w == "back" and nxt in ("home", "then", "when", "in", "at", "there"):
        return 0     # "my horse back home", "back then": a place or a time
    if w == "mind" and (nxt.endswith("ing") or nxt in ("not", "if")):
        return 0     # "would you mind passing": a polite request, no care
    if w in AWAY or w in CARE or said_of(w, FRAIL):
        return -1
    if said_of(w, STURDY) or w.endswith("proof") and len(w) > 7:
        return +1        # sturdy, and bulletproof, shatterproof, childproof ...
    if w in CLOSER or w in CONTACT or w in CARELESS:
        return +1
    return 0


def said_of(word: str, words: set[str]) -> bool:
    """The word or its singular ("syringes", "cushions") in the set."""
    return word in words or len(word) > 4 and word.endswith("s") and (word[:-1] in words or word[:-2] in words)


def _ordered_not(words: list[str], k: int) -> bool:
    """Is words[k] under "must not", "should not", "do not" (an order, not a description:
    "they do not tip" says what they are like)?"""
    return any(words[j] in ("must", "should", "do", "shall") and words[j + 1] == "not"
               and not (words[j] == "do" and j > 0 and words[j - 1] in _SUBJECTS) for j in range(max(0, k - 4), k))


_SUBJECTS = {"they", "it", "he", "she", "object", "objects", "which", "that", "these", "those"}

