"""Words for several obstacles at once: every one ("everything", "all of them"), the two just named
("both of them"), the others ("the rest", "everything else"), and the ones left out ("everything
except the mirror", "apart from the cat, ...", "other than that")."""

from __future__ import annotations

from typing import TYPE_CHECKING, Collection, Sequence

if TYPE_CHECKING:
    from .mentions import Mention

# Words that name every obstacle at once.
_GENERIC = [
    ("everything",), ("every", "obstacle"), ("every", "object"), ("all", "obstacles"), ("all", "objects"),
    ("all", "the", "obstacles"), ("all", "the", "objects"), ("all", "of", "them"), ("both", "of", "them"),
    ("the", "obstacles"), ("obstacles",), ("any", "obstacle"), ("each", "obstacle"),
    ("all", "of", "it"), ("any", "of", "them"), ("each", "of", "them"), ("every", "one", "of", "them"), ("them", "all"),
    ("the", "whole", "lot"), ("the", "two", "of", "them"), ("the", "pair", "of", "them"),
    ("all", "three"), ("all", "four"), ("all", "five"), ("all", "six"), ("the", "three", "of", "them"),
    ("the", "four", "of", "them"), ("the", "five", "of", "them"),
]
# Words for "the others": every type the prompt does not name ("careful with the cat; the rest is fine").
_OTHERS = [
    ("the", "rest"), ("all", "the", "rest"), ("the", "rest", "of", "them"), ("the", "others"), ("all", "the", "others"),
    ("everything", "else"), ("anything", "else"), ("everyone", "else"), ("everybody", "else"), ("all", "else"),
    ("the", "other", "ones"), ("the", "other", "obstacles"), ("the", "other", "things"), ("the", "other", "stuff"),
    ("all", "the", "other", "obstacles"), ("all", "the", "other", "things"), ("every", "other", "obstacle"),
    ("all", "other", "obstacles"), ("the", "remaining", "ones"), ("whatever", "else"),
]
OTHERS = frozenset(_OTHERS)
# "the rest of the aisle" is no obstacle; "the rest of them" is
_REST_OF = {"them", "it", "us", "obstacles", "things", "stuff", "objects"}
# After (or before) a word for every obstacle, the ones left out: "everything except the mirror".
EXCEPT = {("except",), ("besides",), ("excluding",), ("but",), ("apart", "from"), ("other", "than"), ("aside", "from"),
          ("save", "for"), ("except", "for"), ("bar",)}
FRONTED = EXCEPT - {("but",), ("bar",)}
# "keep away from the cat; other than that, go closer to everything": everything else
_BUT_THAT = {("other", "than", "that"), ("apart", "from", "that"), ("aside", "from", "that"), ("besides", "that"),
             ("except", "for", "that"), ("otherwise",)}
# Words for "the two just named": the types the prompt names, or both types of a room of two.
_BOTH = {("both", "of", "them"), ("the", "two", "of", "them"), ("the", "pair", "of", "them")}
# "all three": every type, when the room has that many.
_COUNTED = {"three": 3, "four": 4, "five": 5, "six": 6}
# "the puppy chews everything": a word for all things, not for the obstacles, unless after one of these
_TOWARDS_ALL = {"from", "around", "past", "near", "by", "to", "with", "of", "round", "about", "give", "avoid", "hug",
                "mind", "for", "at", "pass", "passing", "passed", "approach", "skim", "brush", "clear", "circle",
                "dodge", "treat", "and", "like", "nearer", "closer", "towards", "toward", "beside"}
_OBJECT_VERBS_BEFORE = {"chews", "chew", "knocks", "knock", "loves", "love", "likes", "hates", "sniffs", "eats",
                        "bites", "grabs", "touches", "scratches", "breaks"}
# "scared of everything", "barks at everyone": said of all things and people, not of the obstacles
_FEELING_BEFORE = {"scared", "afraid", "frightened", "terrified", "nervous", "jealous", "wary", "suspicious", "barks",
                   "growls", "hisses", "stares", "snaps", "lunges", "jumps", "yells", "curious"}
_SENTENCE_END = {".", "!", "?", ";"}
_BETWEEN_NAMES = ("the", "a", "my", "and", "or", ",", "that", "this", "your")


def several(text: str, tokens: Sequence, mentions: Sequence["Mention"], types: Sequence[str],
            taken: set[int]) -> list["Mention"]:
    """Mentions (kind "all") for the words of the prompt that name several types."""
    from .mentions import Mention

    lows = [t.low for t in tokens]
    named = list(mentions)
    out: list[Mention] = []
    for phrase in sorted(_GENERIC + _OTHERS, key=len, reverse=True):
        n = len(phrase)
        for i in range(len(tokens) - n + 1):
            if tuple(lows[i:i + n]) != phrase or any(k in taken for k in range(i, i + n)):
                continue
            if phrase[-1] == "rest" and i + n + 1 < len(lows) and lows[i + n] == "of" and lows[i + n + 1] == "the" and (
                    i + n + 2 >= len(lows) or lows[i + n + 2] not in _REST_OF):
                continue                 # "the rest of the aisle"
            if phrase == ("everything",) and said_of_things(lows, i, named):
                continue                 # "the puppy chews everything", "the cat is scared of everything"
            taken.update(range(i, i + n))
            left_out = _left_out(lows, i, i + n, named)
            if phrase in _OTHERS or _but_that_before(lows, i):
                left_out |= {m.type for m in named}
            for t in _generic_types(phrase, named, types):
                if t not in left_out:
                    out.append(Mention(t, i, i + n, text[tokens[i].start:tokens[i + n - 1].end], "all"))
    return out


def others_named_apart(mentions: Sequence["Mention"]) -> list["Mention"]:
    """Drop from "the rest" the types named by words found after it was read (a kind, "the
    dogs"; a nearby noun): "careful with the dogs; the rest you can go closer to" is not about
    the dogs again."""
    named = {m.type for m in mentions if m.kind != "all"}
    return [m for m in mentions
            if not (m.kind == "all" and m.type in named and tuple(m.text.lower().split()) in OTHERS)]


def _sentence(lows: Sequence[str], i: int) -> tuple[int, int]:
    """The token range of the sentence holding token i."""
    start = max((k + 1 for k in range(i) if lows[k] in _SENTENCE_END), default=0)
    end = next((k for k in range(i, len(lows)) if lows[k] in _SENTENCE_END), len(lows))
    return start, end


def _left_out(lows: Sequence[str], start: int, end: int, named: Sequence["Mention"]) -> set[str]:
    """The types named after "except", "apart from" ... later in the sentence of a word for every
    obstacle, or after such a phrase that opens the sentence ("Apart from the cat, ...")."""
    first, last = _sentence(lows, start)
    out: set[str] = set()
    for k in list(range(end, last)) + [first]:
        for phrase in (EXCEPT if k >= end else FRONTED):
            if tuple(lows[k:k + len(phrase)]) == phrase:
                out |= _names_after(lows, k + len(phrase), named)
    return out


def _names_after(lows: Sequence[str], after: int, named: Sequence["Mention"]) -> set[str]:
    out: set[str] = set()
    for m in sorted(named, key=lambda m: m.start):
        if m.start >= after and all(w in _BETWEEN_NAMES for w in lows[after:m.start]):
            out.add(m.type)
            after = m.end
    return out


def _but_that_before(lows: Sequence[str], i: int) -> bool:
    return any(tuple(lows[k:k + len(p)]) == p for p in _BUT_THAT for k in range(i))


def said_of_things(lows: Sequence[str], i: int, named: Collection["Mention"]) -> bool:
    """Is "everything" ("everyone") said of all things (people) rather than of the obstacles, in a
    prompt that names one ("the puppy chews everything", "the dog barks at everyone")?"""
    if not any(m.kind in ("name", "alias", "typo", "part") for m in named):
        return False
    before = lows[i - 1] if i else ""
    if before in _OBJECT_VERBS_BEFORE or before in ("of", "at") and i > 1 and lows[i - 2] in _FEELING_BEFORE:
        return True
    return before not in _TOWARDS_ALL and before.isalpha()


def _generic_types(phrase: tuple[str, ...], mentions: Sequence["Mention"], types: Sequence[str]) -> list[str]:
    """The types a word for several obstacles stands for (none when it cannot be these)."""
    named = list(dict.fromkeys(m.type for m in mentions if m.kind != "all"))
    if phrase in _BOTH:
        return named if len(named) >= 2 else list(types) if len(types) == 2 else []
    count = next((_COUNTED[w] for w in phrase if w in _COUNTED), None)
    if count is not None and count != len(types):
        return []
    return list(types)
