"""Where a word for an obstacle may stand in a prompt: after an article, a possessive or
a preposition ("from the couch", "my bike"), or as a clause's subject ("Gramps is fine with
it"); never a word of the scene (robot, goal, path, room ...) or one the example sentences
say again and again.  ``nouns.py`` decides which type, if any, such a word names."""

from __future__ import annotations

from typing import Collection, Mapping

from .text import _tokenize

_OPENERS = {"the", "a", "an", "my", "our", "his", "her", "their", "this", "that", "these", "those",
            "from", "around", "near", "past", "by", "to", "of", "with", "about", "for", "beside", "behind",
            "toward", "towards", "into", "at", "off", "avoid", "hug", "mind", "both"}
FUNCTION_WORDS = _FUNCTION = {"the", "a", "an", "and", "or", "but", "it", "its", "them", "they", "you", "me", "him", "her", "us",
             "this", "that", "these", "those", "there", "here", "is", "are", "was", "were", "be", "been", "not",
             "all", "any", "some", "every", "each", "other", "one", "ones", "thing", "things", "way", "time",
             "next", "last", "same", "too", "very", "so", "more", "less", "bit", "lot", "little", "much", "again",
             "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve", "twenty"}
SCENE_COUNT = 6           # an example word this frequent (pronoun copies included) is a word of the scene
_SCENE = {"robot", "goal", "start", "path", "route", "way", "trip", "run", "trial", "turn", "corner", "floor", "wall",
          "door", "doorway", "room", "house", "home", "place", "area", "spot", "hall", "hallway", "corridor",
          "kitchen", "office", "garden", "yard", "building", "side", "left", "right", "middle", "edge", "centre",
          "center", "end", "front", "back", "time", "distance", "gap", "space", "margin", "clearance", "speed"}
_CLAUSE_STARTS = {".", "!", "?", ";", ",", ":", "and", "but", "while", "so", "because"}
_SUBJECT_VERBS = {"is", "are", "was", "were", "has", "have", "had", "does", "doesn't", "isn't", "aren't", "wasn't",
                  "won't", "will", "can", "can't", "may", "might", "must", "needs", "seems", "looks", "gets",
                  "likes", "hates", "minds", "would", "should", "could"}


def scene_words(example_counts: Mapping[str, int]) -> set[str]:
    """Words that never name a type: the scene's (robot, goal, path, room, the kitchen it is
    in) and those said again and again in the hand-written examples (distance, gap, way ...);
    a noun an example mentions once or twice ("the oven", "my grandfather") may still be one."""
    return _SCENE | {w for w, n in example_counts.items() if n >= SCENE_COUNT}


def noun_candidates(text: str, taken: Collection[int], dictionary: Collection[str]) -> list[tuple[int, int, str]]:
    """Runs of one or two unknown words after an opener, or starting a clause as its subject
    ("Gramps is fine with it"): (start, end) token range and text."""
    tokens = _tokenize(text)
    out = []
    k = 0
    while k < len(tokens):
        tok = tokens[k]
        if k not in taken and _unknown(tok.low, dictionary):
            end = k + 1
            if end < len(tokens) and end not in taken and _unknown(tokens[end].low, dictionary):
                end += 1
            starts = k == 0 or tokens[k - 1].low in _CLAUSE_STARTS
            subject = starts and end < len(tokens) and tokens[end].low in _SUBJECT_VERBS
            if k and tokens[k - 1].low in _OPENERS or subject:
                out.append((k, end, text[tok.start:tokens[end - 1].end]))
                k = end
        k += 1
    return out


def _unknown(word: str, dictionary: Collection[str]) -> bool:
    return word.isalpha() and len(word) >= 3 and word not in _FUNCTION and word not in dictionary
