"""The example sentences the classifier learns from (prompts/intents/, the paper's Table I)."""

from __future__ import annotations

import hashlib
import re
from pathlib import Path
from typing import Sequence

from ..resources import data_path
from .clauses import split_units
from .embedding import ModelError
from .grammar import expand
from .text import PLACEHOLDER

CLASSES = ("away", "closer", "none")
MARKER_OF_CLASS = {"away": -1, "closer": +1, "none": 0}


def parse_marker(text: str, types: Sequence[str] | None = None) -> dict[str, int]:
    """``"vase=-1,toy=0"`` -> ``{"vase": -1, "toy": 0}``; raises ValueError."""
    marker: dict[str, int] = {}
    for part in text.split(","):
        if not part.strip():
            continue
        name, sep, value = part.partition("=")
        name = " ".join(name.split())
        if not sep or not name or value.strip() not in ("-1", "0", "+1", "1", "+0", "-0"):
            raise ValueError(f"bad marker entry {part.strip()!r}; expected type=-1, type=0 or type=+1")
        marker[name] = int(value)
    if types is not None:
        missing = [t for t in types if t not in marker]
        extra = [t for t in marker if t not in types]
        if extra:
            raise ValueError(f"marker names unknown type {extra[0]!r}")
        for t in missing:
            marker[t] = 0
        marker = {t: marker[t] for t in types}
    return marker


_PRONOUN_SLOT = re.compile(r"\b(?:the|a|this|that|your|my)\s+\{obj\}(?!')", re.IGNORECASE)


def load_examples(folder: Path | None = None, grammar: bool = True) -> list[tuple[str, str]]:
    """The training clauses, placeholder-normalised, as (text, class) pairs.

    ``intents/<class>.txt`` hold one clause per line with ``{obj}`` for the type;
    ``intents/grammar.txt`` is the phrase grammar (``grammar.py``), each of its
    clauses cut as the interpreter cuts a prompt (left out with ``grammar=False``);
    ``paper_table1.tsv`` holds the paper's prompts with their markers.
    """
    return _examples(folder, grammar)[1]


def load_example_sets(folder: Path | None = None) -> tuple[list[tuple[str, str]], list[tuple[str, str]]]:
    """The hand-written examples (with the paper's) and all the examples, read once."""
    return _examples(folder, True)


def _examples(folder: Path | None, grammar: bool) -> tuple[list[tuple[str, str]], list[tuple[str, str]]]:
    folder = data_path("prompts") if folder is None else Path(folder)
    examples: list[tuple[str, str]] = []
    for label in CLASSES:
        path = folder / "intents" / f"{label}.txt"
        if not path.is_file():
            raise ModelError(f"{path}: example sentences are missing")
        for line in path.read_text(encoding="utf-8").splitlines():
            line = line.strip()
            if line and not line.startswith("#"):
                examples.append((" ".join(line.replace("{obj}", PLACEHOLDER).split()), label))
                # the same clause about "it", as in "..., so keep away from it"
                pronoun = _PRONOUN_SLOT.sub("it", line.replace("the {obj}'s", "its"))
                if "{obj}" not in pronoun and pronoun != line:
                    examples.append((" ".join(pronoun.split()), label))
    rules = folder / "intents" / "grammar.txt"
    generated = _grammar_examples(rules) if grammar and rules.is_file() else []
    paper_examples: list[tuple[str, str]] = []
    paper = folder / "paper_table1.tsv"
    if paper.is_file():
        for line in paper.read_text(encoding="utf-8").splitlines():
            if not line.strip() or line.startswith("#"):
                continue
            prompt, _, marker_text = line.partition("\t")
            marker = parse_marker(marker_text)
            units, _ = split_units(prompt, list(marker))
            for unit in units:
                values = {marker[t] for t in unit.types}
                if len(values) == 1:
                    label = {v: k for k, v in MARKER_OF_CLASS.items()}[values.pop()]
                    paper_examples.append((unit.text, label))
    return examples + paper_examples, examples + generated + paper_examples


# the code that turns the grammar into examples: a change to any of it changes the cached expansion
_CUTTING_CODE = ("grammar.py", "clauses.py", "mentions.py", "several.py", "text.py")


def _cutting_code_digest() -> bytes:
    here = Path(__file__).resolve().parent
    return b"".join(hashlib.sha256((here / name).read_bytes()).digest() for name in _CUTTING_CODE)


def _grammar_examples(rules: Path) -> list[tuple[str, str]]:
    """The grammar's clauses, cut as the interpreter cuts a prompt; cached on disk (a second
    or two to compute), keyed by the grammar file and the code that expands and cuts it."""
    import json

    from .embedding import _cache_dir, _save

    digest = hashlib.sha256(_cutting_code_digest() + rules.read_bytes()).hexdigest()[:32]
    path = _cache_dir() / f"grammar-{digest}.json"
    try:
        cached = json.loads(path.read_text(encoding="utf-8"))
        if isinstance(cached, list) and all(isinstance(r, list) and len(r) == 2 for r in cached):
            return [(str(t), str(label)) for t, label in cached]
    except (OSError, ValueError):
        pass
    out = []
    for line, label in expand(rules):
        text = " ".join(line.replace("{obj}", PLACEHOLDER).split())
        units, _ = split_units(text, [PLACEHOLDER])
        out.append((units[0].text if len(units) == 1 else text, label))
    _save(path, lambda f: f.write(json.dumps(out).encode("utf-8")))
    return out


def example_words(examples: list[tuple[str, str]]) -> dict[str, int]:
    """The words of the example sentences with their counts (lower case): the
    vocabulary spelling is corrected towards, and words that never name a type."""
    from collections import Counter

    counts = Counter(re.findall(r"[a-z]+", "\n".join(text for text, _ in examples).lower()))
    counts.pop(PLACEHOLDER, None)
    return dict(counts)


def _examples_digest(examples: list[tuple[str, str]]) -> str:
    h = hashlib.sha256()
    for text, label in examples:
        h.update(f"{label}\t{text}\n".encode())
    return h.hexdigest()
