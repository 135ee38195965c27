"""Text of a prompt: checks, words, and negation."""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass
from typing import Collection, Mapping

MAX_PROMPT_CHARS = 10_000
PLACEHOLDER = "object"


class PromptError(ValueError):
    """The prompt cannot be interpreted (empty, too long, control characters)."""


_CONTROL_OK = {"\t"}
# what people type for an apostrophe ("don‘t", "don´t", "don`t"), read as the one the rules know (U+2019)
APOSTROPHES = str.maketrans({"\u2018": "\u2019", "\u00b4": "\u2019", "`": "\u2019", "\u02bc": "\u2019",
                             "\u2032": "\u2019"})


def check_prompt(prompt: object) -> str:
    """Return the prompt stripped, or raise PromptError with a one-line reason."""
    if not isinstance(prompt, str):
        raise PromptError(f"the prompt must be text, not {type(prompt).__name__}")
    text = prompt.strip()
    if not text:
        raise PromptError("the prompt is empty")
    if len(text) > MAX_PROMPT_CHARS:
        raise PromptError(f"the prompt is too long ({len(text)} characters; at most {MAX_PROMPT_CHARS})")
    for i, ch in enumerate(text):
        if ch in _CONTROL_OK:
            continue
        if unicodedata.category(ch) in ("Cc", "Cs") or ch in "\u2028\u2029":
            raise PromptError(f"the prompt contains a control character (U+{ord(ch):04X}) at position {i + 1}")
    return text


_TOKEN = re.compile(r"[^\W_]+(?:['\u2019][^\W_]+)?|[.!?;]+|[,:]|[\u2014\u2013]|-{1,2}|\S", re.UNICODE)



@dataclass(frozen=True)
class _Token:
    text: str
    low: str
    start: int
    end: int


def _tokenize(text: str) -> list[_Token]:
    return [_Token(m.group(), _plain(m.group()), m.start(), m.end()) for m in _TOKEN.finditer(text)]


def _plain(word: str) -> str:
    word = word.lower().replace("\u2019", "'")
    if word.endswith("'s"):
        word = word[:-2]
    elif word.endswith("s'"):
        word = word[:-1]
    return word


_NEG_DROP = re.compile(r"\b(?:do|does|did)\s+not\b|\b(?:don|doesn|didn)['\u2019]t\b|\bdont\b|\bnever\b|\bnot\b|\bno\b",
                       re.IGNORECASE)
_NEG_VERB = re.compile(r"\b(\w+?)n['\u2019]t\b", re.IGNORECASE)
_NEG_IRREGULAR = {"wo": "will", "ca": "can", "sha": "shall"}


def strip_negation(text: str) -> tuple[str, bool]:
    """The clause without its negation words, and whether it had any.

    The classifier sees the embedding of the affirmative clause together with
    the fact that it was negated, so "don't go near" and "go near" are told
    apart even where the sentence embedding hardly differs.
    """
    out, n1 = _NEG_DROP.subn(" ", text)
    out, n2 = _NEG_VERB.subn(lambda m: _NEG_IRREGULAR.get(m.group(1).lower(), m.group(1)), out)
    out = " ".join(out.split())
    return (out or text), bool(n1 or n2)


def correct_spelling(text: str, dictionary: Mapping[str, int], known: Collection[str]) -> str:
    """The text with misspelt words put right ("kep awya" -> "keep away", "dont" -> "don't").

    A word that is neither ``known`` (real English words) nor in ``dictionary``
    (the words of the example sentences, with their counts) becomes the most
    frequent dictionary word within one edit (two for words of seven letters or
    more); words with no such neighbour stay as they are. The nearest word wins; of words
    as near, one the typo only dropped letters from (the commonest slip: "nerer" is
    "nearer", not "never"; "nver" is "never", not "over"), then one that is no negation
    (a negation put in by a guess turns the reading around), then the most frequent.
    """
    from .mentions import _edit_distance

    def fix(m: re.Match) -> str:
        word = m.group()
        low = word.lower()
        if len(low) < 3 or low in dictionary or low in known or not low.isalpha():
            return word
        budget = 1 if len(low) < 7 else 2
        best = []
        for w, n in dictionary.items():
            if abs(len(w) - len(low)) <= budget and (d := _edit_distance(low, w, budget)) <= budget:
                best.append((-d, _dropped_letters(low, w), w not in _NEGATIONS, n, w))
        return max(best)[-1] if best else word

    text = re.sub(r"\b[A-Za-z]+\b", lambda m: _BARE_CONTRACTIONS.get(m.group().lower(), m.group()), text)
    return re.sub(r"[A-Za-z]+", fix, text)


def _dropped_letters(typo: str, word: str) -> bool:
    """Is the typo the word with some letters left out?"""
    letters = iter(word)
    return len(word) > len(typo) and all(c in letters for c in typo)


_NEGATIONS = {"never", "not", "no", "nor", "none", "nothing", "nowhere", "neither", "don't", "dont"}

# contractions typed without their apostrophe ("dont avoid it")
_BARE_CONTRACTIONS = {w.replace("'", ""): w for w in (
    "don't", "doesn't", "didn't", "can't", "won't", "isn't", "aren't", "wasn't", "weren't", "shouldn't",
    "wouldn't", "couldn't", "mustn't", "needn't", "haven't", "hasn't", "hadn't", "you're", "it'd", "you'd")}
