"""Cutting a prompt into clauses, each with the obstacle types it is about."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Sequence

from .mentions import Mention, find_mentions
from .several import EXCEPT, FRONTED, OTHERS
from .text import PLACEHOLDER, _Token, _tokenize

_HARD = re.compile(r"^[.!?;]+$")
_CLITIC = re.compile(r"['\u2019]s$", re.IGNORECASE)
_SOFT_PUNCT = {",", ":", "\u2014", "\u2013", "-", "--", "(", ")", "\"", "/"}
_LABEL_MARKS = {":", "-", "--", "\u2014", "\u2013"}
_SPLIT_WORDS = {"but", "and", "or", "while", "whereas", "although", "though", "however", "yet",
                "meanwhile", "also", "plus", "because", "since", "otherwise", "instead", "except", "besides",
                "excluding"}
# "everything except the mirror": what follows is left out of the clause before, never borrows its predicate
_EXCEPT_WORDS = {"except", "besides", "excluding"}
_RELATIVE = {"which", "who", "whose", "that", "as", "since", "because", "it", "it's", "its", "he", "she", "they"}
# words that point back to the types just left out ("... except the music box, keep away from that")
_BACK = {"them", "it", "that", "those", "these", "him", "her", "they", "he", "she"}
_CONTRAST_WORDS = {"but", "while", "whereas", "although", "though", "however", "yet", "instead", "otherwise"}
_COORD_WORDS = {"and", "or", "nor", ",", "&", "the", "a", "an", "my", "your", "our", "both", "either",
                "neither", "this", "that", "these", "those", "his", "her", "their", "as", "well"}
_COORD_LINKS = {"and", "or", "nor", ",", "&"}
# after "X, and the Y", a verb that agrees with Y alone, or a modal, makes Y the subject of a clause
# of its own ("be careful with the baker, and the mixer is fine"); without the comma the words before
# may be a subject ("getting close to the kiln and the shelf is dangerous")
_SINGULAR_VERBS = {"is", "was", "has", "needs", "does", "seems", "looks", "gets", "deserves", "isn't", "wasn't",
                   "hasn't", "doesn't", "needn't"}
_MODALS = {"can", "could", "should", "must", "may", "might", "will", "would", "can't", "cannot", "won't",
           "shouldn't", "wouldn't", "couldn't", "mustn't"}
# words that open a clause after a word for the others ("... and the rest you can pass", "... can be")
_OTHERS_CLAUSE = {"you", "u", "we", "are", "get", "seem", "look", "need", "needn't", "don't"} | _MODALS
_LIST_END = {"", ",", ":", "and", "or", "nor", "&", "as", "too", "both", "all", "please", "alike", "\u2014", "-", ")"}
_BARE_WORDS = {"the", "a", "an", "both", "my", "your", "our", "his", "her", "its", "their", "this", "that",
               "these", "those", "too", "also", "as", "well", "either", "neither", "nor", "of", "with",
               "plus", "and", "or", "then", "please", "so", "for", "about", "to", "same", "goes"}


@dataclass
class _Segment:
    sentence: int
    start: int  # token range [start, end)
    end: int
    lead: str  # the conjunction or punctuation before it
    types: list[str] = field(default_factory=list)
    bare: bool = True
    host: "_Segment | None" = None   # the clause whose predicate this is ("everything except X | can be passed")


@dataclass(frozen=True)
class Unit:
    """A clause (or a few clauses) about the same types, type names replaced by the placeholder."""

    text: str
    types: tuple[str, ...]
    parts: tuple[str, ...]


def split_units(text: str, types: Sequence[str], mentions: Sequence[Mention] | None = None
                ) -> tuple[list[Unit], list[Mention]]:
    """Cut the prompt into clause units, each with the types it is about (in prompt order),
    and return them with the mentions (found by :func:`find_mentions` unless given)."""
    tokens = _tokenize(text)
    mentions = find_mentions(text, types) if mentions is None else sorted(mentions, key=lambda m: m.start)
    in_mention: dict[int, Mention] = {}
    for m in mentions:
        for k in range(m.start, m.end):
            in_mention.setdefault(k, m)

    # "the vase and the toy": a list of types is one noun phrase, not two clauses
    no_split: set[int] = set()
    spans = sorted({(m.start, m.end) for m in mentions})
    starts = {s for s, _ in spans}
    for (s1, e1), (s2, e2) in zip(spans, spans[1:]):
        between = [tokens[k].low for k in range(e1, s2)]
        if between and all(w in _COORD_WORDS for w in between) and any(w in _COORD_LINKS for w in between):
            # "the stove, the bin and the chair" is a list; "the stove, the bin was fine" two clauses
            after = tokens[e2].low if e2 < len(tokens) else ""
            comma_only = not any(w in _COORD_LINKS - {","} for w in between)
            if comma_only and not (after in _LIST_END or e2 in starts or _HARD.match(after)):
                continue
            others = tuple(tokens[k].low for k in range(s2, e2)) in OTHERS
            if _own_subject(tokens, s1, after, "," in between, in_mention, others):
                continue
            no_split.update(range(e1, s2))

    segments: list[_Segment] = []
    sentence, start, lead = 0, 0, ""

    def close(end: int, next_lead: str, hard: bool) -> None:
        nonlocal start, lead, sentence
        if end > start:
            segments.append(_Segment(sentence, start, end, lead))
        start, lead = end + 1, next_lead
        if hard:
            sentence += 1
            lead = ""

    skip, all_seen = 0, False
    for k, tok in enumerate(tokens):
        if skip:
            skip -= 1
            continue
        if k in no_split or k in in_mention:
            continue
        if _HARD.match(tok.text):
            all_seen = False
        elif in_mention.get(k - 1) is not None and in_mention[k - 1].kind == "all":
            all_seen = True
        opens = k == 0 or bool(_HARD.match(tokens[k - 1].text))
        phrase = next((n for n in (2, 1) if tuple(t.low for t in tokens[k:k + n]) in (
            EXCEPT if all_seen else FRONTED if opens else ())), 0)
        if phrase == 1 and tok.low in ("but", "bar") and k and tokens[k - 1].text == ",":
            phrase = 0            # "everything else can be passed closely, but the waiter needs room": a clause
        if phrase and any(j in in_mention for j in range(k + phrase, k + phrase + 3)):
            # "everything but the mirror", "all of them apart from the cow", "Apart from the cat, ..."
            close(k, "except", False)
            start, skip = k + phrase, phrase - 1
            continue
        if _HARD.match(tok.text):
            close(k, "", hard=True)
        elif tok.text in _SOFT_PUNCT and not _in_word(tokens, k) or tok.low in _SPLIT_WORDS:
            close(k, tok.low if tok.low in _SPLIT_WORDS else tok.text, False)
    close(len(tokens), "", True)

    for seg in segments:
        for k in range(seg.start, seg.end):
            m = in_mention.get(k)
            if m is not None:
                for mm in mentions:
                    if (mm.start, mm.end) == (m.start, m.end) and mm.type not in seg.types:
                        seg.types.append(mm.type)
            elif tokens[k].low not in _BARE_WORDS and tokens[k].text not in _SOFT_PUNCT:
                seg.bare = False
        if seg.lead in _EXCEPT_WORDS:
            seg.bare = False

    segments = _predicates_after_exceptions(segments, in_mention, tokens)

    # a bare list of types borrows the predicate of its neighbour in the same sentence
    content = [s for s in segments if not s.bare]
    for seg in segments:
        if not seg.bare or not seg.types:
            continue
        same = [c for c in content if c.sentence == seg.sentence]
        before = [c for c in same if c.start < seg.start]
        after = [c for c in same if c.start > seg.start]
        host = before[-1] if before else after[0] if after else None
        if after and (after[0].lead in _LABEL_MARKS and after[0].start == seg.end + 1 or seg.lead in _LABEL_MARKS):
            host = after[0]       # "scooter - stay away", "... - the ladder, keep clear of it": a label, then what is asked of it
        if host is None:
            seg.bare = False
            content.append(seg)
            content.sort(key=lambda s: s.start)
        else:
            host.types.extend(t for t in seg.types if t not in host.types)

    # every content segment joins a unit: its own if it names types, else a neighbour's
    units: list[list[_Segment]] = []
    pending: list[_Segment] = []
    for idx, seg in enumerate(content):
        if seg.host is not None:
            next(u for u in units if seg.host in u).append(seg)
            continue
        if seg.types:
            units.append(pending + [seg])
            pending = []
            continue
        later_typed = [c for c in content[idx + 1:] if c.types]
        next_same = later_typed and later_typed[0].sentence == seg.sentence
        if not units or (seg.lead in _CONTRAST_WORDS and next_same):
            pending.append(seg)
        elif pending:
            pending.append(seg)
        else:
            units[-1].append(seg)
    if pending and units:
        units[-1].extend(pending)

    out: list[Unit] = []
    for unit in units:
        unit_types = tuple(t for t in types if any(t in s.types for s in unit))
        pieces = tuple(("except " + p if s.lead in _EXCEPT_WORDS else p)
                       for p, s in ((_placeholder_text(text, tokens, s, in_mention, no_split), s) for s in unit) if p)
        out.append(Unit(", ".join(pieces), unit_types, pieces))
    return out, mentions


def _in_word(tokens: list[_Token], k: int) -> bool:
    """Is token k the hyphen of a hyphenated word ("well-behaved") or the slash of "and/or", not a
    dash or a slash between clauses ("closer ok / scooter - stay away")?"""
    return (tokens[k].text in ("-", "/") and 0 < k < len(tokens) - 1 and tokens[k - 1].end == tokens[k].start
            and tokens[k + 1].start == tokens[k].end and tokens[k - 1].text[-1:].isalpha()
            and tokens[k + 1].text[:1].isalpha())


def _own_subject(tokens: list[_Token], first: int, after: str, comma: bool, in_mention: dict[int, Mention],
                 others: bool = False) -> bool:
    """Is the second of two types joined by ", and" the subject of a clause of its own?  Only after
    a clause with words of its own before the first ("keep away from the baker, and the mixer can
    be passed closer"; not "both the baker, and the mixer, need room").  When the second is a word
    for the others, any words after it will do ("careful with the baker, and the rest you can pass
    closer"; not "careful with the baker, and the rest too"), and then even without the comma
    when a subject or a modal follows ("... and the rest you can pass closer")."""
    if not comma and not (others and after in _OTHERS_CLAUSE):
        return False          # "careful with the dogs and the rest you can go closer to" needs no comma
    if others and (after in _LIST_END or _HARD.match(after)):
        return False
    if not others and after not in _SINGULAR_VERBS | _MODALS:
        return False
    k = first - 1
    while k >= 0 and not _HARD.match(tokens[k].text):
        if k not in in_mention and tokens[k].low not in _BARE_WORDS and tokens[k].text not in _SOFT_PUNCT:
            return True
        k -= 1
    return False


def _predicates_after_exceptions(segments: list[_Segment], in_mention: dict[int, Mention],
                                 tokens: list[_Token]) -> list[_Segment]:
    """"Everything except the statue can be passed closer": the words after the types left out
    are the predicate of the clause before, not of those types; a relative clause right after
    them is theirs ("everything except the saw, which is dangerous, can be passed closer")."""
    out: list[_Segment] = []
    host: _Segment | None = None
    left_out: _Segment | None = None     # the types left out, when the clause before had its own predicate
    for seg in segments:
        ends = [m.end for k in range(seg.start, seg.end) if (m := in_mention.get(k)) is not None]
        before = out[-1] if out and out[-1].sentence == seg.sentence else None
        if seg.lead in _EXCEPT_WORDS and before is not None and before.types:
            host, left_out = before, seg if not before.bare else None
            if ends and max(ends) < seg.end:
                host.bare = False
                out.append(_Segment(seg.sentence, seg.start, max(ends), seg.lead, list(seg.types), False))
                out.append(_Segment(seg.sentence, max(ends), seg.end, "", [], False, host))
                continue
        elif host is not None and (host.sentence != seg.sentence or seg.types):
            host = left_out = None
        elif left_out is not None and any(tokens[k].low in _BACK for k in range(seg.start, seg.end)):
            seg.host = left_out      # "pass everything closer except the cat, give it room": the cat's
        elif host is not None and tokens[seg.start].low not in _RELATIVE:
            host.bare = False
            seg.host = host
        out.append(seg)
    return out


def _placeholder_text(
    text: str, tokens: list[_Token], seg: _Segment, in_mention: dict[int, Mention], no_split: set[int]
) -> str:
    parts: list[str] = []
    last_end = tokens[seg.start].start
    k = seg.start
    while k < seg.end:
        tok = tokens[k]
        parts.append(text[last_end:tok.start])
        m = in_mention.get(k)
        if m is not None:
            parts.append(PLACEHOLDER)
            k = max(m.end, k + 1)
            # "the vase and the toy" reads as "the object"
            while True:
                j = k
                while j < seg.end and j in no_split:
                    j += 1
                if not (j > k and j < seg.end and j in in_mention):
                    break
                k = max(in_mention[j].end, j + 1)
            last_end = tokens[k - 1].end
            if _CLITIC.search(tokens[k - 1].text):
                parts.append("'s")        # "the stove's switched off": the verb stays
            continue
        parts.append(tok.text)
        last_end = tok.end
        k += 1
    return " ".join("".join(parts).split())
