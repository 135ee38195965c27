"""The user's words for things: a noun that is no type but means one ("settee" for sofa).

After string matching (``mentions.py``), the nouns of a prompt that name no
type are compared with the types in two ways:

* **WordNet** (``lexicon.py``): the noun means the type (they share a synset:
  couch, sofa), is a kind of it (settee, a small sofa; up to two steps below
  the type's first meaning), or is a close, specific word above it and above
  no other type here (child for toddler; never a word as general as person,
  device or container: at most ``BROADER_LIMIT`` meanings below it).  Two
  different kinds of one thing (chair and sofa, both seats; oven and stove,
  both kitchen appliances) are *kin*: not the same obstacle.
* **the sentence model**: cosine similarity of "noun" and "the noun" to
  "type" and "the type" (and to the type's aliases), averaged.

A noun WordNet relates to a type and at least ``FLOOR_SIMILARITY`` from it is
read as that type, sure; so is a noun whose first physical meaning *is* one of the
type's, however far the sentence model puts them ("vitrine", "gramps": words it
hardly knows).  Without such a relation the similarity alone
decides, and it is trusted less: at least ``MAP_SIMILARITY`` (and clearly
nearer that type than any other) is sure, and so is ``ASK_SIMILARITY`` and more
``CLEAR_MARGIN`` nearer it than any other where WordNet cannot judge (it knows
one of the words only by its last word, or not at all: "drip pole", "shelving
unit"); otherwise it is read so but asked about; kin are never sure.  A noun
farther from every type is no obstacle here ("piano").

Only words where an obstacle would stand are looked at (``candidates.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Collection, Mapping, Sequence

import numpy as np

from .candidates import noun_candidates
from .lexicon import WordNet
from .mentions import Mention

MAP_SIMILARITY = 0.75
ASK_SIMILARITY = 0.62
MARGIN = 0.12             # over the second-nearest type
FAINT_SIMILARITY = 0.45   # in a prompt that names no type and has one such noun, a noun this near one type and
FAINT_MARGIN = 0.15       # FAINT_MARGIN nearer it than any other is read as it and asked about ("desk lights", lamp)
CLEAR_MARGIN = 0.35       # where WordNet cannot judge, this far nearer one type than any other is sure
FLOOR_SIMILARITY = 0.3    # a WordNet relation is trusted down to this similarity
BROADER_LIMIT = 100       # a broader word stands for one type only if this few meanings lie below it
KIN_LIMIT = 250           # kin: two kinds of one thing this specific
TYPE_MEANINGS = 2         # a type's most frequent physical meanings that count
STEPS = 3                 # how far up WordNet's hierarchy a relation is looked for

_PLACES = {"building", "room", "location", "facility", "establishment", "place of business", "passage", "universe",
           "geographical area"}
_THINGS = {6, 13, 17, 27}      # lexicographer files: artifact, food, object, substance
_STRONG = ("synonym", "narrower", "broader", "head")
_SAYS = {"synonym": "means {}", "narrower": "a kind of {}", "broader": "a word for {}", "kin": "kin of {}",
         "head": "a {apex}, as the {} is"}


@dataclass(frozen=True)
class Relation:
    """What WordNet says of a noun and a type: kind, steps up from each to where they meet."""

    kind: str                 # synonym, narrower (the noun is a kind of the type), broader, kin
    steps: int
    apex: str                 # the meaning where they meet
    main: bool = False        # through the noun's first physical meaning (what the word mostly means)

    @property
    def strong(self) -> bool:
        return self.kind in _STRONG

    def says(self, type_name: str) -> str:
        return _SAYS[self.kind].format(type_name, apex=self.apex)


class Lexical:
    """WordNet relations between nouns and the types of one environment."""

    def __init__(self, wordnet: WordNet, types: Sequence[str]):
        self.wordnet = wordnet
        self.types = tuple(types)
        self._type_ancestors: dict[str, dict[int, int] | None] = {}
        self._type_extra: dict[str, int] = {}        # 1 when WordNet knows the type by its last word only

    def _meanings(self, words: str, first_only: bool) -> tuple[list[int], int]:
        """The physical meanings of a word or compound, and 1 when only its last word was found
        (a "glass table" is one step below "table")."""
        wn = self.wordnet
        for form, extra in ((words, 0), (words.replace(" ", ""), 0), (words.split()[-1], 1)):
            if extra and " " not in words:
                break
            found = [o for o in wn.senses(form) if wn.synset(o).physical]
            if found:
                return (found[:1] if first_only else found), extra
        return [], 0

    def _ancestors_of_type(self, type_name: str) -> dict[int, int] | None:
        """The type's first ``TYPE_MEANINGS`` physical meanings and what lies above them (a
        "radiator" is a car's and a room's; the room's is a heater), with the fewest steps to
        each; not its rarer ones (a cat is no lion)."""
        if type_name not in self._type_ancestors:
            meanings, extra = self._meanings(type_name, first_only=False)
            above: dict[int, int] = {}
            # the second meaning counts when the type is its headword (a room's radiator), not when
            # the type is a by-name of something else (a cat is no 'guy')
            meanings = meanings[:1] + [m for m in meanings[1:TYPE_MEANINGS]
                                       if self.wordnet.synset(m).words[0].lower() == type_name.lower()]
            for m in meanings:
                for o, k in self.wordnet.ancestors(m, STEPS).items():
                    above[o] = min(above.get(o, 99), k + extra)
            self._type_ancestors[type_name] = above or None
            self._type_extra[type_name] = extra
        return self._type_ancestors[type_name]

    def is_place(self, noun: str) -> bool:
        """Does the noun mostly mean a place the robot is in ("the school", "this kitchen",
        "the world"), not a thing it passes?"""
        meanings, extra = self._meanings(noun, first_only=True)
        if not meanings or extra:
            return False
        return any(self.wordnet.synset(o).words[0] in _PLACES for o in self.wordnet.ancestors(meanings[0], 6))

    def is_body_part(self, noun: str) -> bool:
        """Does the noun mostly mean a part of the body ("my chest", "her back")?"""
        meanings = self.wordnet.senses(noun)
        return bool(meanings) and any(
            self.wordnet.synset(o).words[0] == "body part" for o in self.wordnet.ancestors(meanings[0], 8))

    def apart_from_a_thing(self, noun: str, after: str = "") -> bool:
        """Does the noun, said alone (``after`` is no thing's name), mostly mean something that is
        no lifeless thing (a flower, a grandfather)?  Then a type's first word of this kind is
        not the type ("the flowers" are no flower bucket, "the grandfather" no grandfather clock;
        but "the china cupboard" may be the china cabinet)."""
        meanings = self.wordnet.senses(noun)
        if not meanings or self.wordnet.synset(meanings[0]).lexfile in _THINGS:
            return False
        following = self.wordnet.senses(after) if after.isalpha() else ()
        return not (following and self.wordnet.synset(following[0]).lexfile in _THINGS)

    def judges(self, noun: str, type_name: str) -> bool:
        """Does WordNet know both words whole (not only by their last word)?"""
        return all(found and not extra for found, extra in (self._meanings(noun, False), self._meanings(type_name, True)))

    def relations(self, noun: str) -> dict[str, Relation]:
        """The closest relation of the noun to each type WordNet relates it to."""
        meanings, extra = self._meanings(noun, first_only=False)
        if not meanings:
            return {}
        mine: dict[int, int] = {}
        for m in meanings:
            for o, k in self.wordnet.ancestors(m, STEPS).items():
                mine[o] = min(mine.get(o, 99), k + extra)
        out: dict[str, Relation] = {}
        for t in self.types:
            theirs = self._ancestors_of_type(t)
            if not theirs:
                continue
            best = None
            for o in mine.keys() & theirs.keys():
                rel = self._relation(mine[o], theirs[o], o, o == meanings[0] and not extra)
                head = extra and mine[o] == 1 and theirs[o] <= 1 + self._type_extra[t]
                if rel is None and head:
                    # known by its last word, and the type is one ("thorny shrubs": a rose is a shrub;
                    # "coffee table", "glass table"): likely, never sure
                    rel = Relation("head", mine[o] + theirs[o], self.wordnet.synset(o).words[0])
                if rel is not None and (best is None or (not best.strong, best.steps) > (not rel.strong, rel.steps)):
                    best = rel
            if best is not None:
                out[t] = best
        broader = [t for t, r in out.items() if r.kind == "broader"]
        if len(broader) > 1:          # a word for several types here names none of them
            out = {t: r for t, r in out.items() if t not in broader}
        return out

    def _relation(self, i: int, j: int, apex: int, main: bool) -> Relation | None:
        name = self.wordnet.synset(apex).words[0]
        if i == 0 and j == 0:
            return Relation("synonym", 0, name, main)
        if j == 0 and i <= 2:
            return Relation("narrower", i, name)
        below = self.wordnet.below(apex)
        if i == 0 and j <= 2 and below <= BROADER_LIMIT:
            return Relation("broader", j, name)
        if i and j and i + j <= 3 and below <= KIN_LIMIT:
            return Relation("kin", i + j, name)
        return None


class NounMatcher:
    """Nearest type of a noun in WordNet and in the embedding space; embeddings are cached."""

    def __init__(self, encode: Callable[[Sequence[str]], np.ndarray], types: Sequence[str],
                 aliases: Mapping[str, Sequence[str]] | None = None,
                 wordnet: "WordNet | Callable[[], WordNet | None] | None" = None):
        self._encode = encode
        self.types = tuple(types)
        self._cache: dict[str, np.ndarray] = {}
        # every name of a type (its own and its aliases'): a noun is as near a type as to its nearest name
        self._names = [(k, name) for k, t in enumerate(self.types) for name in (t, *(aliases or {}).get(t, ()))]
        self._types = self._vectors([name for _, name in self._names])
        self._wordnet = wordnet           # or a function giving it, called on the first noun
        self._lexical: Lexical | None = None

    @property
    def lexical(self) -> Lexical | None:
        if self._lexical is None and self._wordnet is not None:
            wn = self._wordnet if isinstance(self._wordnet, WordNet) else self._wordnet()
            self._wordnet = None
            if wn is not None:
                self._lexical = Lexical(wn, self.types)
        return self._lexical

    def _vectors(self, words: Sequence[str]) -> np.ndarray:
        missing = [w for w in dict.fromkeys(w.lower() for w in words) if w not in self._cache]
        if missing:
            E = self._encode([form for w in missing for form in (w, f"the {w}")])
            for i, w in enumerate(missing):
                v = E[2 * i] + E[2 * i + 1]
                self._cache[w] = v / max(float(np.linalg.norm(v)), 1e-12)
        return np.stack([self._cache[w.lower()] for w in words])

    def similarities(self, nouns: Sequence[str]) -> np.ndarray:
        """Similarity of each noun (rows) to each type (columns): to the type's nearest name."""
        by_name = self._vectors(nouns) @ self._types.T
        S = np.full((len(nouns), len(self.types)), -1.0)
        for j, (k, _) in enumerate(self._names):
            S[:, k] = np.maximum(S[:, k], by_name[:, j])
        return S

    def nearest(self, nouns: Sequence[str]) -> list[tuple[str, float, float]]:
        """For each noun: the nearest type in the embedding space, its similarity, and the second-nearest's."""
        if not nouns:
            return []
        out = []
        for row in self.similarities(nouns):
            order = np.argsort(-row)
            second = float(row[order[1]]) if len(order) > 1 else -1.0
            out.append((self.types[int(order[0])], float(row[order[0]]), second))
        return out

    def match(self, noun: str, sims: np.ndarray, faint: bool = False) -> tuple[str, float, Relation | None, bool] | None:
        """The type a noun stands for: (type, similarity, WordNet's relation, sure), or None."""
        relations = self.lexical.relations(noun) if self.lexical is not None else {}
        strong = [(t, r) for t, r in relations.items()
                  if r.strong and (sims[self.types.index(t)] >= FLOOR_SIMILARITY or r.kind == "synonym" and r.main)]
        if strong:
            strong.sort(key=lambda tr: (tr[1].steps, -sims[self.types.index(tr[0])]))
            t, rel = strong[0]
            rivals = [r for u, r in strong[1:] if r.steps == rel.steps]
            return t, float(sims[self.types.index(t)]), rel, not rivals and rel.kind != "head"
        sims = np.array([-1.0 if _first_part(noun, t) else v for t, v in zip(self.types, sims)])
        order = np.argsort(-sims)
        k = int(order[0])
        sim, second = float(sims[k]), float(sims[order[1]]) if len(order) > 1 else -1.0
        if sim - second < MARGIN or sim < ASK_SIMILARITY and (
                not faint or sim < FAINT_SIMILARITY or sim - second < FAINT_MARGIN):
            return None
        t, rel = self.types[k], relations.get(self.types[k])
        if sim < ASK_SIMILARITY:
            return t, sim, rel, False     # faint, but far nearer one type than any other: asked about
        clear = sim - second >= CLEAR_MARGIN and (self.lexical is None or not self.lexical.judges(noun, t))
        return t, sim, rel, rel is None and (sim >= MAP_SIMILARITY or clear)

    def kin(self, noun: str, type_name: str) -> bool:
        """Does WordNet make the noun another kind of the same thing as the type ("tricycle", bicycle)?"""
        lexical = self.lexical
        rel = lexical.relations(noun).get(type_name) if lexical is not None else None
        return rel is not None and rel.kind == "kin"

    def mentions(self, text: str, mentions: Sequence[Mention], dictionary: Collection[str]) -> list[Mention]:
        """Mentions for the nouns of ``text`` that stand for a type (kind "near", with their similarity)."""
        taken = {k for m in mentions for k in range(m.start, m.end)}
        cands = noun_candidates(text, taken, dictionary)
        if not cands:
            return []
        out = []
        lexical = self.lexical
        for (start, end, words), sims in zip(cands, self.similarities([c[2] for c in cands])):
            found = self.match(words, sims, faint=not mentions and len(cands) == 1)
            if found is not None and not (found[2] is not None and found[2].strong) and (
                    lexical is not None and lexical.is_place(words)):
                found = None      # near a type in the model's space, but a place: "the school", not the student
            if found is not None:
                t, sim, rel, sure = found
                out.append(Mention(t, start, end, words, "near", sim, rel.says(t) if rel else "", sure))
        return out


def _first_part(noun: str, type_name: str) -> bool:
    """Is the noun the first part of the type's compound ("deck" of deckhand, "book" of bookshelf)?
    Near it in the model's space, it is another thing."""
    name, noun = type_name.lower().replace(" ", ""), noun.lower()
    return " " not in noun and len(name) >= len(noun) + 3 and name.startswith(noun)
