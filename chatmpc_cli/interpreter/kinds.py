"""Words for a kind of obstacle: "give every animal more space", "the people are fine", "all the
furniture". Such a word names each type of the room that WordNet puts below it (a cow and a goat
are animals, a tractor is not); a singular one ("the pet") names a type only when it is the one
of its kind here."""

from __future__ import annotations

from typing import Sequence

from .candidates import FUNCTION_WORDS
from .lexicon import WordNet
from .mentions import Mention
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
_DETERMINERS = {"the", "every", "each", "any", "all", "those", "these", "both", "your", "my", "our", "this", "that"}
_STEPS = 20            # WordNet steps from a type's meaning up to its kind (a cow is 11 below animal)
_TYPE_MEANINGS = 2     # a type's first meanings that count ("guinea pig": a test subject, then the animal)


def kind_members(wordnet: WordNet, kind: str, types: Sequence[str]) -> list[str]:
    """The types WordNet puts below the kind's first meaning, by a type's first meanings (or its
    last word's, for a name WordNet does not have: a "play tent" is a tent). A type with an
    animal's meaning is no person ("guinea pig" is a test subject first)."""
    return [t for t in types if kind in _kinds_of(wordnet, t)]


def _kinds_of(wordnet: WordNet, type_name: str) -> set[str]:
    meanings = (wordnet.senses(type_name) or wordnet.senses(type_name.replace(" ", ""))
                or wordnet.senses(type_name.split()[-1]))[:_TYPE_MEANINGS]
    above = set().union(*(wordnet.ancestors(m, _STEPS) for m in meanings)) if meanings else set()
    kinds = {k for k in set(_KIND_WORDS.values()) if wordnet.senses(k) and wordnet.senses(k)[0] in above}
    return kinds - {"person"} if "animal" in kinds else kinds


def kind_mentions(text: str, mentions: Sequence[Mention], types: Sequence[str],
                  wordnet: WordNet | None) -> list[Mention]:
    """Mentions (kind "kind") for the words of the text that name a kind of obstacle."""
    if wordnet is None:
        return []
    tokens = _tokenize(text)
    taken = {k for m in mentions for k in range(m.start, m.end)}
    out = []
    for k, tok in enumerate(tokens):
        kind = _KIND_WORDS.get(tok.low)
        if kind is None or k in taken:
            continue
        before = tokens[k - 1].low if k else ""
        if before not in _DETERMINERS and k > 1 and tokens[k - 2].low in _DETERMINERS and tokens[k - 1].low.isalpha():
            before = tokens[k - 2].low          # "the class pet"
        elif before not in _DETERMINERS and tok.low not in _NO_DETERMINER:
            continue
        after = tokens[k + 1].low if k + 1 < len(tokens) else ""
        if after not in ("room", "") and after not in FUNCTION_WORDS and any(wordnet.synset(o).physical for o in wordnet.senses(after)[:1]):
            continue        # "the animal doctor": a word that says what kind of thing the next one is
        members = kind_members(wordnet, kind, types)
        plural = tok.low in _PLURAL or before in {"every", "each", "any", "all"} or tok.low.startswith(("every", "any"))
        if not members or (not plural and len(members) > 1):
            continue
        start = next((j for j in (k - 1, k - 2) if j >= 0 and tokens[j].low == before), k)
        out.extend(Mention(t, start, k + 1, text[tokens[start].start:tok.end], "kind") for t in members)
    return out
