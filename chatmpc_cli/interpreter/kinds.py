"""Words for a kind of obstacle: "give every animal more space", "the people are fine", "all the
furniture". Such a word names each type of the room that WordNet puts below it (a cow and a goat
are animals, a tractor is not); a singular one ("the pet") names a type only when it is the one
of its kind here."""

from __future__ import annotations

from functools import lru_cache
from typing import Sequence

from .candidates import FUNCTION_WORDS
from .lexicon import WordNet
from .mentions import Mention
from .several import said_of_things
from .text import _tokenize

# the word a user says -> the WordNet word whose first meaning is the kind
_KIND_WORDS = {
    "animal": "animal", "animals": "animal", "pet": "animal", "pets": "animal", "creature": "animal",
    "creatures": "animal", "critter": "animal", "critters": "animal", "beast": "animal", "beasts": "animal",
    "livestock": "animal",
    "person": "person", "people": "person", "persons": "person", "humans": "person", "human": "person",
    "folks": "person", "everyone": "person", "everybody": "person", "anyone": "person", "anybody": "person",
    "furniture": "furniture", "machine": "machine", "machines": "machine", "machinery": "machine",
}
_NO_DETERMINER = {"everyone", "everybody", "anyone", "anybody", "livestock", "furniture", "machinery", "people",
                  "folks"}
_PLURAL = {"animals", "pets", "creatures", "critters", "beasts", "people", "persons", "humans", "folks", "machines",
           "livestock", "furniture", "machinery"}
_NOT_BETWEEN = {"and", "or", "but", "of", "is", "are", "was", "were", "to", "it", "them", "you", "be", "not"}
_OWNERS = {"your", "my", "our"}       # "my wife", "your owner": not an obstacle of the room
# words WordNet also knows as a noun for some person, said as verbs ("does this place have?"), and the
# words after a verb that show it is one ("... help the ...")
_VERBS = {"have", "has", "had", "do", "does", "did", "get", "got", "make", "made", "take", "need", "needs", "want",
          "like", "look", "looks", "seem", "seems", "use", "run", "runs", "work", "works", "play", "plays", "hold",
          "keep", "see", "know", "say", "come", "comes", "help", "lead", "leads", "guide", "guides"}
_OBJECTS = {"a", "an", "the", "any", "some", "to", "you", "it", "me", "them", "him", "her", "this", "that", "my",
            "your", "our", "their", "his"}
_DETERMINERS = {"the", "every", "each", "any", "all", "those", "these", "both", "your", "my", "our", "this", "that"}
_STEPS = 20            # WordNet steps from a type's meaning up to its kind (a cow is 11 below animal)
_TYPE_MEANINGS = 2     # a type's first meanings that count ("guinea pig": a test subject, then the animal)
CLASS_SIZE = (20, 5000)   # meanings below a noun that names a kind ("bird" ~1,000; "thing", "object" far more)


def kind_members(wordnet: WordNet, kind: str, types: Sequence[str]) -> list[str]:
    """The types WordNet puts below the kind's first meaning, by a type's first meanings (or its
    last word's, for a name WordNet does not have: a "play tent" is a tent). A type with an
    animal's meaning is no person ("guinea pig" is a test subject first)."""
    apex = wordnet.senses(kind)[:1]
    out = []
    for t in types:
        above = _above(wordnet, t)
        if apex and apex[0] in above and not (kind == "person" and _animal(wordnet) in above):
            out.append(t)
    return out


@lru_cache(maxsize=1024)
def _above(wordnet: WordNet, type_name: str) -> frozenset[int]:
    """The meanings above a type's first meanings (once per type: the walk up WordNet is the cost)."""
    meanings = (wordnet.senses(type_name) or wordnet.senses(type_name.replace(" ", ""))
                or wordnet.senses(type_name.split()[-1]))[:_TYPE_MEANINGS]
    return frozenset().union(*(set(wordnet.ancestors(m, _STEPS)) - {m} for m in meanings))


def _animal(wordnet: WordNet) -> int:
    return wordnet.senses("animal")[0]


def _opens(tokens: Sequence, k: int) -> bool:
    return k == 0 or tokens[k - 1].low in (".", "!", "?", ";", ",")


def _names_a_type(mentions: Sequence[Mention]) -> bool:
    return any(m.kind in ("name", "alias", "typo", "part") for m in mentions)


@lru_cache(maxsize=4096)
def _kind_of(wordnet: WordNet, word: str) -> str | None:
    """The kind a word names: one of the everyday words above, or a noun whose first meaning is a
    kind of animal or of person, of a modest size ("birds", "the reptile", "the kids"); not a kind
    of artefact ("the tools fall off it" are not the lawn mower)."""
    if word in _KIND_WORDS:
        return _KIND_WORDS[word]
    if not word.isalpha() or len(word) < 3 or word in FUNCTION_WORDS:
        return None
    senses = wordnet.senses(word)
    if not senses or not CLASS_SIZE[0] <= wordnet.below(senses[0]) <= CLASS_SIZE[1]:
        return None
    above = wordnet.ancestors(senses[0], _STEPS)
    return word if _animal(wordnet) in above or wordnet.senses("person")[0] in above else None


@lru_cache(maxsize=4096)
def _one_of_its_kind(wordnet: WordNet, word: str, types: tuple[str, ...]) -> tuple[str, str] | None:
    """The room's one person (or one animal) type, when the word's first meaning is some person
    (some animal) that names no kind of its own ("lady", "mountaineer"); else None."""
    if not word.isalpha() or len(word) < 3 or word in FUNCTION_WORDS or word in _VERBS:
        return None
    senses = wordnet.senses(word)
    if not senses:
        return None
    above = wordnet.ancestors(senses[0], _STEPS)
    for kind in ("person", "animal"):
        if wordnet.senses(kind)[0] in above:
            members = kind_members(wordnet, kind, types)
            return (members[0], kind) if len(members) == 1 else None
    return None


def kind_mentions(text: str, mentions: Sequence[Mention], types: Sequence[str],
                  wordnet: WordNet | None) -> list[Mention]:
    """Mentions (kind "kind") for the words of the text that name a kind of obstacle."""
    if wordnet is None:
        return []
    tokens = _tokenize(text)
    taken = {k for m in mentions for k in range(m.start, m.end)}
    out = []
    for k, tok in enumerate(tokens):
        if k in taken:
            continue
        opener = next((j for j in (k - 1, k - 2, k - 3) if j >= 0 and tokens[j].low in _DETERMINERS
                       and all(t.low.isalpha() and t.low not in _NOT_BETWEEN and i not in taken
                               for i, t in enumerate(tokens[j + 1:k], j + 1))), None)
        if opener is None and tok.low not in _NO_DETERMINER:
            continue
        kind = _kind_of(wordnet, tok.low)
        if kind is None and opener is not None and tokens[opener].low not in _OWNERS and not _names_a_type(mentions):
            after = tokens[k + 1].low if k + 1 < len(tokens) else ""
            one = None if after in _OBJECTS else _one_of_its_kind(wordnet, tok.low, tuple(types))
            if one is not None:       # "the lady at the till" in a room whose one person is the cashier: asked
                out.append(Mention(one[0], opener, k + 1, text[tokens[opener].start:tok.end], "near",
                                   float("nan"), f"a kind of {one[1]}", False))
            continue
        if kind is None or tok.low in _NO_DETERMINER and kind == "person" and (said_of_things(
                [t.low for t in tokens], k, mentions) or _opens(tokens, k) and _names_a_type(mentions)):
            continue          # "the dog barks at everyone", "anyone could trip over the bucket"
        after = tokens[k + 1].low if k + 1 < len(tokens) else ""
        if after not in ("room", "") and after not in FUNCTION_WORDS and any(wordnet.synset(o).physical for o in wordnet.senses(after)[:1]):
            continue        # "the animal doctor": a word that says what kind of thing the next one is
        members = kind_members(wordnet, kind, types)
        before = tokens[opener].low if opener is not None else ""
        plural = (tok.low in _PLURAL or before in {"every", "each", "any", "all"} or tok.low.startswith(("every", "any"))
                  or kind == tok.low and tok.low.endswith("s") and not tok.low.endswith("ss"))
        if not members or (not plural and len(members) > 1):
            continue
        start = opener if opener is not None else k
        out.extend(Mention(t, start, k + 1, text[tokens[start].start:tok.end], "kind") for t in members)
    return out
