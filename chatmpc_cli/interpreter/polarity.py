"""The polarity layer: which way a clause's distance and care words point, negation included.

Sentence embeddings place "stay far from it" next to "stay close to it" (both
are about distance) and hardly move when "don't" is added.  This layer reads
the few words that carry the direction instead:

* direction words: *far, further, wide, away, clear, back, berth, room, space,
  distance, gap, detour* point away (-1); *close, near, tight, snug, hug,
  brush, skim, squeeze* point closer (+1); care words (*careful, gentle, wary,
  mind, worry, tiptoe, scared*) point away, contact words (*touch, bump, hit,
  scrape*) closer;
* negation (*don't, never, not, no need to, stop, nowhere ...*) turns around
  the first direction word after it in its clause (and the ones right next to
  it: "so far away"); "not ... enough" asks for more of it, so no turn;
* *less, smaller, reduce, shrink* turn the clause's words around ("less room");
* a complaint about the last run turns them around once: excess (*too close, so
  far, such a detour, far too much space, pointless, why ...*), or a past-tense
  account (*you kept a huge distance, you went very close*);
* a contact word told of the last run (*you bumped, you almost hit*) and a near
  miss ask to keep further away;
* questions (*how far ...?*) and contentment (*just right, the same distance,
  as it is*) give no vote.

:func:`polarity` returns -1, 0 or +1 and the words it went by; 0 when the
clause holds no such word or its words disagree.  The classifier weighs this
vote with the embedding's (``classifier.py``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from .cues import (  # the words this layer reads
    AVOIDING, BREAKS, CANCELLING_NEGATORS, CANCELS, CARE, CONTACT, CONTACT_PAST, CONTENT, DREAD, EXCESS_CLAUSE,
    EXCESS_NEXT, FRAIL, LESS, LIKING, LOCATIVE, MODALS, MODIFIED, NEAR_MISS, NEAR_MISS_PAST, NEGATORS,
    NOT_OKAY, PAST, POLITE, QUESTION, RECKLESS, ROOM, SCANT, SCANT_BEFORE, SHRUG, STATE, STURDY, THAN_NEEDED,
    UN_WORDS, WORRY, YES_NO,
)
from .words import word_direction, said_of, clause_words


@dataclass(frozen=True)
class Polarity:
    sign: int                     # -1 away, +1 closer, 0 no vote
    cues: tuple[str, ...] = ()    # the words it went by, signed ("-far", "+closer")
    content: bool = False         # content with how it is ("just right", "the same distance"): a vote for none



def _segments(words: list[str]) -> list[tuple[list[str], str]]:
    """The clause cut at its conjunctions and punctuation, each piece with the word before it."""
    out, cur, lead = [], [], ""
    for k, w in enumerate(words):
        if w == "so" and k + 1 < len(words) and (word_direction(words, k + 1) or words[k + 1] in MODIFIED):
            cur.append(w)     # "so far", "so much": excess, not "so keep clear"
        elif w in BREAKS:
            if cur:
                out.append((cur, lead))
            cur, lead = [], w
        else:
            cur.append(w)
    if cur:
        out.append((cur, lead))
    return out


def _complains(seg: list[str], k: int, excess: bool, past: bool) -> bool:
    """Does the segment complain of too much of seg[k] ("too close", "you kept a huge distance")?"""
    w = seg[k]
    if said_of(w, FRAIL) or said_of(w, STURDY):
        return False
    if w in WORRY:
        return k > 0 and seg[k - 1] in ("too", "so")
    return excess or (past and w not in CARE)


def _segment_votes(seg: list[str], request: bool = False, opening: bool = True) -> list[tuple[int, str]]:
    """Signed direction words of one segment (between breaks) of a clause; ``request``
    for the if-clause of a polite request ("I'd be glad if you kept further")."""
    if seg[0] in QUESTION and (len(seg) < 2 or seg[1] not in ("about", "if")):
        return []
    if opening and seg[0] in ("is", "was", "are", "were", "does", "did", "has"):
        return []        # a yes/no question about the type (not "... and are still fragile")
    mood = _Mood.of(seg, request)
    past, excess, enough, scant = mood.past, mood.excess, mood.enough, mood.scant
    votes: list[tuple[int, str]] = []
    negation: int | None = None     # index of the pending negator
    last_flipped = -2
    k = 0
    while k < len(seg):
        w = seg[k]
        if w in UN_WORDS:
            votes.append((UN_WORDS[w] * (-1 if negation is not None else 1), w))
            negation = None
        elif w == "not" and votes and NOT_OKAY.match(" ".join(seg[k:k + 2])):
            if not (excess or past):     # "such a big arc was not needed" complains once, not twice
                votes = [(-s, v) for s, v in votes]     # "closer than that is not okay"
            k += 1
        elif w in CANCELS and negation is not None:
            negation = None      # "don't hesitate to", "never fail to"
        elif scant and w in ROOM:
            votes.append((-1, w))
            negation = None
        elif w in CANCELLING_NEGATORS and negation is not None:
            negation = None      # "never pass it without room", "don't stop giving it room": the two cancel
        elif w == "not" and negation is not None and k - negation == 1 and seg[negation] == "not":
            negation = None      # "don't NOT give it room": the two cancel
        elif w in NEGATORS:
            if w in ("avoid", "avoiding"):
                votes.append((-1 if negation is None and not excess else +1, w))
                if negation is not None:
                    negation = None
                    k += 1
                    continue
            negation = k
        elif w in CONTACT_PAST and k > 0 and seg[k - 1] in NEAR_MISS | _CONTACT_BY:
            votes.append((-1 if negation is None else +1, w))
            negation = None
        elif w in NEAR_MISS_PAST and k > 0 and seg[k - 1] in NEAR_MISS | {"just"}:
            votes.append((-1, f"{seg[k - 1]} {w}"))      # "you barely avoided it"
            negation = None
        elif w in ("close", "near") and k + 2 < len(seg) and seg[k + 1] == "to" and seg[k + 2] in CONTACT:
            votes.append((-1, f"{w} to {seg[k + 2]}"))
            k += 2
        elif (sign := word_direction(seg, k)) != 0:
            if w in CONTACT and k > 0 and seg[k - 1] in NEAR_MISS:
                sign, negated = -1, False
            else:
                negated = negation is not None or last_flipped == k - 1
                if negated and not enough:
                    sign, last_flipped, negation = -sign, k, None
                elif not negated and _complains(seg, k, excess, past):
                    sign = -sign     # a complaint: there was too much of it
            votes.append((sign, w))
        k += 1
    return _kept([(-s, v) for s, v in votes] if mood.less else votes)


_CONTACT_BY = {"you", "it", "robot", "almost", "actually", "literally", "just", "even", "totally", "really"}


def _kept(votes: list[tuple[int, str]]) -> list[tuple[int, str]]:
    """A worry outvotes the rest ("nervous near it"); a place word ("near") counts only alone."""
    if any(w in WORRY for _, w in votes):
        return [(s, w) for s, w in votes if w in WORRY]
    if len(votes) > 1:
        return [(s, w) for s, w in votes if w not in LOCATIVE] or votes
    return votes


@dataclass(frozen=True)
class _Mood:
    """What a whole segment says about its direction words: "less" turns them all around,
    a past-tense account or excess makes them a complaint, "enough" keeps a negation from
    turning them, "too little room" asks for more whatever else is said."""

    less: bool
    past: bool
    excess: bool
    enough: bool
    scant: bool

    @classmethod
    def of(cls, seg: list[str], request: bool) -> "_Mood":
        pairs = list(zip(seg, seg[1:]))
        modal = any(w in MODALS for w in seg)
        excess = any(w in EXCESS_CLAUSE for w in seg) or any(
            a in EXCESS_NEXT and (word_direction(seg, k + 1) or b in MODIFIED) for k, (a, b) in enumerate(pairs)
        ) or any(a == "than" and b in THAN_NEEDED for a, b in pairs)
        return cls(less=any(w in LESS for w in seg),
                   past=not modal and not request and any(w in PAST for w in seg),
                   excess=excess, enough="enough" in seg,
                   scant=any(a in SCANT_BEFORE and b in SCANT for a, b in pairs))


def _before_comparison(words: list[str]) -> list[str]:
    """The words before a comparison ("stop avoiding it like it's going to bite", "as if it
    were glass"): what follows mocks the caution, it asks nothing itself."""
    for k, w in enumerate(words):
        if k and (w == "like" and words[k - 1] not in LIKING or w in ("if", "though") and words[k - 1] == "as"):
            return words[:k - (w != "like")]
    return words


def _harm_first(votes: list[tuple[int, str]]) -> list[tuple[int, str]]:
    """What a thing is like and the state it is in, when they disagree: harm wins, caution first
    ("empty, and they tip over", "weighs 80 kilos but rolls into things", "glued, and still wobbly");
    a direction word said outright is never overruled."""
    harm = [(s, w) for s, w in votes if s < 0 and (said_of(w, FRAIL) or w in WORRY or w in CARE)]
    reassuring = [(s, w) for s, w in votes if s > 0 and (w in STATE or w == "junk" or w == "like" or said_of(w, STURDY))]
    if harm and reassuring:
        return [v for v in votes if v not in reassuring]
    return votes


def _comparison(before: list[str], compared: list[str]) -> list[tuple[int, str]]:
    """A comparison that mocks the last run: around it "like it would bite" (too careful, +1),
    past it "like a maniac" (reckless, -1); "treat it like glass" asks for care."""
    if any(w in RECKLESS for w in compared):
        # "you swerved like crazy": so much avoiding was too much; "drove past it like crazy" reckless
        return [(+1, "like")] if any(w in AVOIDING for w in before) else [(-1, "like")]
    mood = _Mood.of(before, False)
    if (mood.past or mood.excess) and any(said_of(w, FRAIL) or w in DREAD for w in compared):
        return [(+1, "like")]
    if before[0] in ("treat", "handle"):
        return [(-1, "like")]
    return []


def _wh_question(words: list[str]) -> bool:
    """A wh-question ("what shampoo ...", "how many candles ..."), not an exclamation ("what a
    waste", "how silly")."""
    if words[0] not in QUESTION or len(words) < 2 or words[1] in ("a", "an"):
        return False
    return words[0] != "how" or words[1] in ("many", "much", "old", "long", "often", "come", "is", "are", "does",
                                             "do", "did", "was", "tall", "heavy")


def polarity(text: str) -> Polarity:
    """The direction the clause's words point to, or 0 (see the module's docstring)."""
    words = clause_words(text)
    low = " ".join(words)
    if any(re.search(rf"\b{phrase}\b", low) for phrase in CONTENT):
        return Polarity(0, ("=content",), content=True)
    if re.search(r"\b(near miss|close call|close shave)\b", low):
        return Polarity(-1, ("-near miss",))
    if any(re.search(rf"\b{phrase}\b", low) for phrase in SHRUG):
        return Polarity(+1, ("+shrug",))
    votes = []
    polite = False
    before = _before_comparison(words)
    for seg, lead in _segments(before):
        if lead not in ("if", "unless", "when", "whenever") or polite:     # a condition asks for nothing by itself
            votes.extend(_segment_votes(seg, request=lead == "if", opening=lead not in ("and", "but", "so", ",")))
        polite = any(w in POLITE for w in seg)
    asks = words and (words[0] in YES_NO or _wh_question(words))
    if not votes and asks and not any(word_direction(words, k) for k in range(len(words))):
        return Polarity(0, ("=question",), content=True)     # "is the winch what they use?", "what shampoo ...?"
    votes = _harm_first(votes)
    if not votes and before and len(before) < len(words):
        votes = _comparison(before, words[len(before):])
    cues = tuple(f"{'+' if s > 0 else '-'}{w}" for s, w in votes)
    if not votes or (any(s > 0 for s, _ in votes) and any(s < 0 for s, _ in votes)):
        return Polarity(0, cues)
    return Polarity(votes[0][0], cues)
