"""The user's words for things: a noun that is no type but means one ("bicycle" for bike).

After string matching (``mentions.py``), the nouns of a prompt that name no
type are compared with the types in the sentence model's embedding space
(cosine similarity of "noun" and "the noun" to "type" and "the type", averaged).
A noun at least ``MAP_SIMILARITY`` from one type, and clearly nearer to it than
to any other, is read as that type with a note; one between
``ASK_SIMILARITY`` and ``MAP_SIMILARITY`` is read so too, but the interpreter
asks first; one farther from every type is no obstacle here.

Only words where an obstacle would stand are looked at: after an article, a
possessive or a preposition ("from the couch", "my bike"), never a word of the
example sentences (robot, goal, distance, room ...) or a function word.
"""

from __future__ import annotations

from typing import Callable, Collection, Mapping, Sequence

import numpy as np

from .mentions import Mention
from .text import _tokenize

MAP_SIMILARITY = 0.75
ASK_SIMILARITY = 0.62
MARGIN = 0.12             # over the second-nearest type

_OPENERS = {"the", "a", "an", "my", "our", "his", "her", "their", "this", "that", "these", "those",
            "from", "around", "near", "past", "by", "to", "of", "with", "about", "for", "beside", "behind",
            "toward", "towards", "into", "at", "off", "avoid", "hug", "mind", "both"}
_FUNCTION = {"the", "a", "an", "and", "or", "but", "it", "its", "them", "they", "you", "me", "him", "her", "us",
             "this", "that", "these", "those", "there", "here", "is", "are", "was", "were", "be", "been", "not",
             "all", "any", "some", "every", "each", "other", "one", "ones", "thing", "things", "way", "time",
             "next", "last", "same", "too", "very", "so", "more", "less", "bit", "lot", "little", "much", "again"}


def noun_candidates(text: str, taken: Collection[int], dictionary: Collection[str]) -> list[tuple[int, int, str]]:
    """Runs of one or two unknown words after an opener: (start, end) token range and text."""
    tokens = _tokenize(text)
    out = []
    k = 1
    while k < len(tokens):
        tok = tokens[k]
        opener = tokens[k - 1].low in _OPENERS
        if opener and k not in taken and _unknown(tok.low, dictionary):
            end = k + 1
            if end < len(tokens) and end not in taken and _unknown(tokens[end].low, dictionary):
                end += 1
            out.append((k, end, text[tok.start:tokens[end - 1].end]))
            k = end
        k += 1
    return out


def _unknown(word: str, dictionary: Collection[str]) -> bool:
    return word.isalpha() and len(word) >= 3 and word not in _FUNCTION and word not in dictionary


class NounMatcher:
    """Nearest type of a noun in the embedding space; embeddings are cached."""

    def __init__(self, encode: Callable[[Sequence[str]], np.ndarray], types: Sequence[str],
                 aliases: Mapping[str, Sequence[str]] | None = None):
        self._encode = encode
        self.types = tuple(types)
        self._cache: dict[str, np.ndarray] = {}
        # every name of a type (its own and its aliases'): a noun is as near a type as to its nearest name
        self._names = [(k, name) for k, t in enumerate(self.types) for name in (t, *(aliases or {}).get(t, ()))]
        self._types = self._vectors([name for _, name in self._names])

    def _vectors(self, words: Sequence[str]) -> np.ndarray:
        missing = [w for w in dict.fromkeys(w.lower() for w in words) if w not in self._cache]
        if missing:
            E = self._encode([form for w in missing for form in (w, f"the {w}")])
            for i, w in enumerate(missing):
                v = E[2 * i] + E[2 * i + 1]
                self._cache[w] = v / max(float(np.linalg.norm(v)), 1e-12)
        return np.stack([self._cache[w.lower()] for w in words])

    def nearest(self, nouns: Sequence[str]) -> list[tuple[str, float, float]]:
        """For each noun: the nearest type, its similarity, and the second-nearest's."""
        if not nouns:
            return []
        by_name = self._vectors(nouns) @ self._types.T
        S = np.full((len(nouns), len(self.types)), -1.0)
        for j, (k, _) in enumerate(self._names):
            S[:, k] = np.maximum(S[:, k], by_name[:, j])
        out = []
        for row in S:
            order = np.argsort(-row)
            second = float(row[order[1]]) if len(order) > 1 else -1.0
            out.append((self.types[int(order[0])], float(row[order[0]]), second))
        return out

    def mentions(self, text: str, mentions: Sequence[Mention], dictionary: Collection[str]) -> list[Mention]:
        """Mentions for the nouns of ``text`` that are near a type (kind "near", with their similarity)."""
        taken = {k for m in mentions for k in range(m.start, m.end)}
        cands = noun_candidates(text, taken, dictionary)
        out = []
        for (start, end, words), (t, sim, second) in zip(cands, self.nearest([c[2] for c in cands])):
            if sim >= ASK_SIMILARITY and sim - second >= MARGIN:
                out.append(Mention(t, start, end, words, "near", sim))
        return out
