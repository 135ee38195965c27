"""Where a prompt names an obstacle type: whole names, plurals, typos; words for several at once are
``several.py``'s."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Collection, Mapping, Sequence

from .embedding import ModelError, default_model_path
from .text import _plain, _tokenize

_MATERIAL_OF = {"made", "built", "carved", "cast", "moulded", "molded"}
# Short function words never taken for a type on their own.
_NEVER_PARTIAL = {"can", "the", "a", "an", "of", "in", "on", "at", "to", "and", "or", "is", "it", "big",
                  "small", "old", "new", "red", "top", "box"}


@dataclass(frozen=True)
class Mention:
    """Where a prompt names an obstacle type: token range [start, end) and the words used."""

    type: str
    start: int
    end: int
    text: str
    kind: str = "name"          # name, alias, typo, part, all (words for every obstacle), kind (kinds.py), near (a nearby noun)
    similarity: float = 1.0     # for kind "near": cosine similarity of the noun to the type
    relation: str = ""          # for kind "near": what WordNet says of the noun and the type ("" for nothing)
    sure: bool = True           # for kind "near": sure enough to apply without asking

    @property
    def exact(self) -> bool:
        return _plain(self.text) in _surface_forms(self.type)


# plurals no rule makes ("children" for a type "child", "firemen" for "fireman")
_IRREGULAR = {"child": "children", "person": "people", "man": "men", "woman": "women", "mouse": "mice",
              "goose": "geese", "ox": "oxen", "foot": "feet", "tooth": "teeth", "louse": "lice", "die": "dice"}


def _plurals(word: str) -> set[str]:
    forms = {word, word + "s", word + "es"}
    if word.endswith("y") and len(word) > 2 and word[-2] not in "aeiou":
        forms.add(word[:-1] + "ies")
    if word.endswith("f"):
        forms.add(word[:-1] + "ves")
    if word.endswith("fe"):
        forms.add(word[:-2] + "ves")
    for one, many in _IRREGULAR.items():
        if word.endswith(one):
            forms.add(word[:len(word) - len(one)] + many)     # "fireman" -> "firemen"
    return forms


def _surface_forms(type_name: str) -> set[str]:
    words = type_name.lower().split()
    head = _plurals(words[-1])
    return {" ".join(words[:-1] + [h]) for h in head} | ({"".join(words[:-1]) + h for h in head} if len(words) > 1 else set())


_VOCAB: set[str] | None = None


def _english_words() -> set[str]:
    """Whole words of the default model's vocabulary: real words are never typos."""
    global _VOCAB
    if _VOCAB is None:
        words: set[str] = set()
        try:
            vocab = default_model_path() / "vocab.txt"
            for line in vocab.read_text(encoding="utf-8").splitlines():
                if line.isalpha() and len(line) > 1:
                    words.add(line)
        except (OSError, ModelError):
            pass
        _VOCAB = words
    return _VOCAB


def _edit_distance(a: str, b: str, limit: int) -> int:
    """Damerau-Levenshtein (optimal string alignment) distance, capped at limit + 1."""
    if abs(len(a) - len(b)) > limit:
        return limit + 1
    prev2 = None
    prev = list(range(len(b) + 1))
    for i in range(1, len(a) + 1):
        cur = [i] + [0] * len(b)
        for j in range(1, len(b) + 1):
            cost = 0 if a[i - 1] == b[j - 1] else 1
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1] and prev2 is not None:
                cur[j] = min(cur[j], prev2[j - 2] + 1)
        if min(cur) > limit:
            return limit + 1
        prev2, prev = prev, cur
    return prev[-1]


def _typo_budget(word: str) -> int:
    return 0 if len(word) < 3 else 1 if len(word) < 7 else 2


def _word_matches(token: str, word: str, fuzzy: bool) -> bool:
    """Does one prompt word stand for one word of a type name (plural, typo)?"""
    forms = _plurals(word)
    if token in forms:
        return True
    if not fuzzy or not token.isalpha() or len(token) < 3 or token in _english_words():
        return False
    budget = _typo_budget(word)
    return any(_edit_distance(token, f, budget) <= budget for f in (word, word + "s"))


def find_mentions(text: str, types: Sequence[str], aliases: Mapping[str, Sequence[str]] | None = None) -> list[Mention]:
    """Where the text names each type: whole names or aliases (any case), plurals, typos,
    a unique last word of a multi-word name ("table" for "glass table"), a compound's
    last part ("shelves" for "bookshelf"), and words for all obstacles."""
    tokens = _tokenize(text)
    lows = [t.low for t in tokens]
    found: list[tuple[int, int, str, int, str]] = []  # start, end, type, quality (lower is better), kind
    names = [(t, t) for t in types] + [(t, a) for t in types for a in (aliases or {}).get(t, ())]
    type_words = {name.lower(): [w.low for w in _tokenize(name)] for _, name in names}    # "x-ray" is x, -, ray
    one_word_names = {f for ws in type_words.values() if len(ws) == 1 for f in _plurals(ws[0])}
    for t, name in names:
        words = type_words[name.lower()]
        kind = "name" if name == t else "alias"
        n = len(words)
        for i in range(len(tokens)):
            if i > 1 and lows[i - 1] == "of" and lows[i - 2] in _MATERIAL_OF:
                continue     # "he isn't made of glass": what something is made of, not the obstacle
            # the full name, word by word
            if i + n <= len(tokens):
                window = lows[i:i + n]
                exact = [_word_matches(w, tw, fuzzy=False) for w, tw in zip(window, words)]
                if all(exact):
                    found.append((i, i + n, t, 0, kind))
                    continue
                if n > 1 and any(exact) and (not any(w in _english_words() for w, e in zip(window, exact) if not e)
                                             or _one_slip_at_the_end(window, words, exact, one_word_names)):
                    joined = " ".join(window)
                    budget = _typo_budget(name)
                    if _edit_distance(joined, name.lower(), budget) <= budget:
                        found.append((i, i + n, t, 1, "typo"))
                        continue
                if all(_word_matches(w, tw, fuzzy=True) for w, tw in zip(window, words)):
                    found.append((i, i + n, t, 1, "typo"))
                    continue
            if i + 1 < len(tokens) and lows[i] + lows[i + 1] in _surface_forms(name) and n == 1:
                found.append((i, i + 2, t, 0, kind))     # "book shelfs" for bookshelf
                continue
            if n > 1 and kind == "name":
                # written as one word ("trashcan"), or only one of its words ("the table")
                if lows[i] in _surface_forms(name):
                    found.append((i, i + 1, t, 0, kind))
                    continue
                for k, tw in enumerate(words):
                    if len(tw) < 4 or tw in _NEVER_PARTIAL:
                        continue
                    others = [o for o, other in names if o != t and tw in type_words[other.lower()]]
                    if not others and _word_matches(lows[i], tw, fuzzy=(k == n - 1)):
                        found.append((i, i + 1, t, 2, "part"))
                        break
            elif _compound_part(lows[i], words[0]):
                found.append((i, i + 1, t, 2, "part"))
    # keep the best, non-overlapping matches
    found.sort(key=lambda f: (-(f[1] - f[0]), f[3], f[0]))     # "the shoping cart" is the cart, not a shopper
    taken: set[int] = set()
    mentions: list[Mention] = []
    for start, end, t, _, kind in found:
        if any(k in taken for k in range(start, end)):
            continue
        taken.update(range(start, end))
        mentions.append(Mention(t, start, end, text[tokens[start].start:tokens[end - 1].end], kind))
    mentions = own_words_dropped(mentions, lows)
    from .several import several      # it builds Mentions

    mentions += several(text, tokens, mentions, types, taken)
    mentions.sort(key=lambda m: (m.start, list(types).index(m.type)))
    return mentions


_OWNERS = {"your", "my", "our", "his", "her", "their"}
_ROBOT = {"robot", "robot's", "bot"}
_OF_THE = {("on", "your"), ("of", "your"), ("on", "the"), ("of", "the")}


def _one_slip_at_the_end(window: Sequence[str], words: Sequence[str], exact: Sequence[bool],
                         names: Collection[str] = ()) -> bool:
    """"the dj boot": every word of the name but its long last one exact, and that one a real
    word a letter away from it, and no other type's name ("the glass vase" is the vase)."""
    return (all(exact[:-1]) and not exact[-1] and len(words[-1]) >= 4 and window[-1] not in names
            and _edit_distance(window[-1], words[-1], 1) == 1)


# a type's name said as the verb of an order: first in its clause, then a determiner
_CLAUSE_OPENERS = {"", ".", "!", "?", ";", ",", "please", "just", "and", "then", "so", "don't", "never"}
_DEBRIS = {"broken", "shattered", "smashed", "spilled", "spilt", "loose", "stray"}
_DETERMINERS_AFTER_VERB = {"the", "a", "an", "this", "that", "these", "those", "my", "our", "all"}


def own_words_dropped(mentions: list[Mention], lows: Sequence[str],
                      body_part: Callable[[str], bool] | None = None,
                      no_thing: Callable[[str], bool] | None = None) -> list[Mention]:
    """Without the words that are not an obstacle of the room: a type's name said as a possessive
    before another type ("the potter's wheel" is the wheel), a part of a name said of the robot
    ("the wheels on your robot", "your wheels"), and, given ``body_part``, a body part said with
    its owner ("my chest is sore"), given ``no_thing``, a name's first word said alone that mostly
    means no lifeless thing ("the flowers" are no flower bucket)."""
    starts = {m.start for m in mentions}
    out = []
    for m in mentions:
        if m.kind == "part" and no_thing is not None and _first_word(m) and not m.text.endswith("'s") \
                and no_thing(_plain(m.text), lows[m.end] if m.end < len(lows) else ""):
            continue          # "the flowers", "the grandfather"
        plural_owner = m.end + 1 in starts and m.end < len(lows) and lows[m.end] in ("'", "\u2019")
        if (m.text.lower().endswith(("'s", "\u2019s")) or m.kind == "part") and m.end in starts or plural_owner:
            continue          # "the potter's wheel", "the kids' fish tank", "the glass vase" (not the glass case)
        if m.start > 1 and (lows[m.start - 2], lows[m.start - 1]) in (("like", "a"), ("like", "an")):
            continue          # "the guard is like a statue": what it is compared to
        before = lows[m.start - 1] if m.start else ""
        after = lows[m.end] if m.end < len(lows) else ""
        if m.kind in ("part", "near") and m.end - m.start == 1 and (
                before == "to" or after in ("up", "aside")):
            continue          # "took weeks to set up": a verb, not the train set
        if m.kind == "part" and before in _DEBRIS:
            continue          # "broken glass near the cat": the glass is no glass table
        if m.end - m.start == 1 and before in _CLAUSE_OPENERS and after in _DETERMINERS_AFTER_VERB \
                and not lows[m.start].endswith("s"):
            continue          # "skip the small talk": a verb that opens an order, not the skip
        robots = tuple(lows[m.end:m.end + 2]) in _OF_THE and m.end + 2 < len(lows) and lows[m.end + 2] in _ROBOT
        if robots or m.kind in ("part", "near", "typo", "alias") and (
                before == "your" or before in _OWNERS and body_part is not None and body_part(m.text)):
            continue
        out.append(m)
    return out


def _first_word(m: Mention) -> bool:
    """Is a part mention one of its type's first words, not the last ("fire" of "fire truck")?"""
    words = m.type.lower().split()
    return len(words) > 1 and _plain(m.text) not in _plurals(words[-1]) and _edit_distance(_plain(m.text), words[-1], 2) > 2


def _compound_part(token: str, word: str) -> bool:
    """Is the token the last part of a one-word compound type ("shelves" of "bookshelf")?"""
    if len(word) < 7 or not token.isalpha():
        return False
    for k in range(3, len(word) - 3):
        part = word[k:]
        if token in _plurals(part) and part in _english_words():
            return True
    return False
