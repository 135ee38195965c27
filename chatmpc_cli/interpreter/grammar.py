"""The phrase grammar (prompts/intents/grammar.txt): thousands of labelled clauses for the classifier.

A template such as ``away*90  <dont> <approach_vp> <tail>`` is expanded by
drawing every slot at random (slots may hold slots) until up to 90 distinct
clauses are found.  The draw is seeded by the template's text, so the same
file always gives the same clauses, and editing one template changes only its
own clauses.  The output is (text, class) pairs with the type written as
``{obj}``, like the lines of away.txt, closer.txt and none.txt.
"""

from __future__ import annotations

import hashlib
import random
import re
from pathlib import Path

_SLOT = re.compile(r"<([a-z_]+)>")
_TEMPLATE = re.compile(r"^(away|closer|none)\*(\d+)\t(.+)$")
_MAX_DEPTH = 8


class GrammarError(ValueError):
    """A line of the grammar file cannot be read."""


def read_grammar(path: Path) -> tuple[dict[str, list[str]], list[tuple[str, int, list[str]]]]:
    """Slots (name -> alternatives) and templates (class, count, alternatives) of a grammar file."""
    slots: dict[str, list[str]] = {}
    templates: list[tuple[str, int, list[str]]] = []
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        line = raw.rstrip()
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        if line.startswith("= "):
            name, sep, body = line[2:].partition(":")
            if not sep or not re.fullmatch(r"[a-z_]+", name.strip()):
                raise GrammarError(f"{path}:{number}: expected '= name: alt | alt'")
            slots[name.strip()] = [a.strip() for a in body.split("|")]
            continue
        m = _TEMPLATE.match(line)
        if not m:
            raise GrammarError(f"{path}:{number}: expected 'away*N<TAB>template' (or closer, none)")
        templates.append((m.group(1), int(m.group(2)), [a.strip() for a in m.group(3).split(" | ") if a.strip()]))
    for name, alts in slots.items():
        for alt in alts:
            for used in _SLOT.findall(alt):
                if used not in slots:
                    raise GrammarError(f"{path}: slot <{name}> uses unknown slot <{used}>")
    for label, _, alts in templates:
        for alt in alts:
            for used in _SLOT.findall(alt):
                if used not in slots:
                    raise GrammarError(f"{path}: a {label} template uses unknown slot <{used}>")
    return slots, templates


def _draw(text: str, slots: dict[str, list[str]], rng: random.Random, depth: int = 0) -> str:
    if depth > _MAX_DEPTH:
        raise GrammarError(f"slots nest deeper than {_MAX_DEPTH}: {text!r}")
    return _SLOT.sub(lambda m: _draw(rng.choice(slots[m.group(1)]), slots, rng, depth + 1), text)


def _tidy(text: str) -> str:
    text = " ".join(text.split())
    text = re.sub(r"\s+([,;.!?])", r"\1", text)
    text = re.sub(r"([,;])(?=[,;.!?])", "", text).strip(" ,;")
    text = re.sub(r"^[,;.\-]\s*", "", text)
    return text[:1].upper() + text[1:] if text else text


def expand(path: Path) -> list[tuple[str, str]]:
    """The grammar's clauses as (text, class) pairs, ``{obj}`` for the type; deterministic."""
    slots, templates = read_grammar(path)
    out: list[tuple[str, str]] = []
    seen: set[str] = set()
    for label, count, alts in templates:
        seed = hashlib.sha256(f"{label}|{'|'.join(alts)}".encode()).digest()
        rng = random.Random(int.from_bytes(seed[:8], "big"))
        found = 0
        for _ in range(count * 6):
            if found >= count:
                break
            text = _tidy(_draw(rng.choice(alts), slots, rng))
            key = text.lower()
            if "{obj}" not in text or key in seen:
                continue
            seen.add(key)
            out.append((text, label))
            found += 1
    return out
