"""The interpreter A = f_up o f_int for the obstacle types of one environment."""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..theta import GAMMA_MIN
from .classifier import IntentClassifier, _trained_classifier, features
from .clauses import Unit, split_units
from .embedding import Embedder, load_embedder
from .examples import CLASSES, MARKER_OF_CLASS, load_examples
from .mentions import _is_generic
from .text import check_prompt, strip_negation
from .updater import Updater, UpdateState, get_updater, state_to_dict

CONFIDENCE_THRESHOLD = 0.5


@dataclass(frozen=True)
class Clause:
    """One piece of the prompt about some types, as classified."""

    text: str
    types: tuple[str, ...]
    label: str = "none"
    confidence: float = 0.0


@dataclass(frozen=True)
class Intent:
    """Output of f_int: the update marker and a note explaining it."""

    prompt: str
    marker: Mapping[str, int]
    note: str
    clauses: tuple[Clause, ...] = ()


@dataclass(frozen=True)
class Interpretation:
    """One step of the personalization loop: marker and theta before/after."""

    prompt: str
    marker: Mapping[str, int]
    gamma_before: Mapping[str, float]
    gamma_after: Mapping[str, float]
    note: str
    state: UpdateState = field(default_factory=dict)    # the updater's state after this step

    def as_dict(self) -> dict:
        out = {
            "prompt": self.prompt,
            "marker": dict(self.marker),
            "gamma_before": dict(self.gamma_before),
            "gamma_after": dict(self.gamma_after),
            "note": self.note,
        }
        if self.state:
            out["updater_state"] = state_to_dict(self.state)
        return out


_DIRECTION = {-1: "keep further away", +1: "may come closer"}


class Interpreter:
    """f_int and f_up for the obstacle types of one environment.

    The sentence model is loaded lazily, once per process, on the first prompt
    (or by :meth:`load`); switching to other types reuses it.  ``embedder`` is
    any object with ``name``, ``identity`` and ``encode(sentences) -> array``
    to use instead of a sentence-transformers model.
    """

    def __init__(
        self,
        types: Sequence[str],
        model: str | os.PathLike | None = None,
        threshold: float = CONFIDENCE_THRESHOLD,
        examples: Path | None = None,
        embedder: "Embedder | None" = None,
    ):
        types = tuple(" ".join(str(t).split()) for t in types)
        if not types or any(not t for t in types):
            raise ValueError("an interpreter needs at least one obstacle type")
        if len(set(t.lower() for t in types)) != len(types):
            raise ValueError(f"obstacle types repeat: {', '.join(types)}")
        self.types = types
        self.model = model
        self.threshold = float(threshold)
        self._examples_folder = examples
        self._embedder: Embedder | None = embedder
        self._classifier: IntentClassifier | None = None

    def load(self) -> "Interpreter":
        """Load the model and train the classifier now (otherwise on first use)."""
        if self._classifier is None:
            embedder = self._embedder if self._embedder is not None else load_embedder(self.model)
            examples = load_examples(self._examples_folder)
            self._classifier = _trained_classifier(embedder, examples)
            self._embedder = embedder
        return self

    def with_types(self, types: Sequence[str]) -> "Interpreter":
        """The same model and classifier for another environment's types."""
        other = Interpreter(types, self.model, self.threshold, self._examples_folder, self._embedder)
        other._embedder, other._classifier = self._embedder, self._classifier
        return other

    def classify(self, texts: Sequence[str]) -> np.ndarray:
        """Class probabilities (rows in CLASSES order) of placeholder-normalised clauses."""
        self.load()
        assert self._embedder is not None and self._classifier is not None
        if not texts:
            return np.zeros((0, len(CLASSES)))
        stripped = [strip_negation(t) for t in texts]
        E = self._embedder.encode([t for t, _ in stripped])
        return self._classifier.predict_proba(features(E, [n for _, n in stripped]))

    def _classify_units(self, units: Sequence[Unit]) -> list[tuple[str, float]]:
        """Class and confidence per unit: the unit as a whole, or the one of its
        clauses that asks most clearly for a change ("the vase is an heirloom,
        give it room")."""
        texts: list[str] = []
        spans = []
        for u in units:
            cands = [u.text] + (list(u.parts) if len(u.parts) > 1 else [])
            spans.append((len(texts), len(texts) + len(cands)))
            texts.extend(cands)
        P = self.classify(texts)
        wish = [CLASSES.index("away"), CLASSES.index("closer")]
        out = []
        for a, b in spans:
            block = P[a:b]
            row = block[int(np.argmax(block[:, wish].max(axis=1)))] if b - a > 1 else block[0]
            k = int(np.argmax(row))
            out.append((CLASSES[k], float(row[k])))
        return out

    def extract(self, prompt: str) -> Intent:
        """f_int: the update marker of a prompt, with a note saying why."""
        text = check_prompt(prompt)
        units, mentions = split_units(text, self.types)
        marker = {t: 0 for t in self.types}
        names = ", ".join(self.types)
        if not units:
            note = f"no change: the prompt names none of the obstacle types here ({names})"
            return Intent(text, marker, note, ())
        results = self._classify_units(units)
        clauses = []
        decided: dict[str, tuple[int, float]] = {}
        unsure: dict[str, float] = {}
        silent: set[str] = set()
        for unit, (label, conf) in zip(units, results):
            clauses.append(Clause(unit.text, unit.types, label, conf))
            for t in unit.types:
                if conf < self.threshold:
                    unsure[t] = conf
                elif label == "none":
                    silent.add(t)
                else:
                    decided[t] = (MARKER_OF_CLASS[label], conf)  # a later clause overrides
        notes: list[str] = []
        typos = sorted({(m.text, m.type) for m in mentions if not m.exact and m.text.lower() != m.type.lower()
                        and not _is_generic(m.text)})
        for written, t in typos:
            notes.append(f"read {written!r} as {t}")
        for t in self.types:
            if t in decided:
                marker[t] = decided[t][0]
                notes.append(f"{t}: {_DIRECTION[marker[t]]}")
            elif t in unsure:
                notes.append(f"{t}: unchanged, not sure what is asked (confidence {unsure[t]:.2f} < {self.threshold:.2f})")
            elif t in silent:
                notes.append(f"{t}: unchanged, mentioned without asking to come closer or keep away")
        if not any(marker.values()):
            notes.insert(0, "no change")
        return Intent(text, marker, "; ".join(notes), tuple(clauses))

    def interpret(
        self,
        prompt: str,
        theta: Mapping[str, float],
        update_constant: Mapping[str, float],
        mode: "str | Updater" = "multiplicative",
        gamma_min: float = GAMMA_MIN,
        state: UpdateState | None = None,
    ) -> Interpretation:
        """f_up(f_int(prompt), theta): one step of the personalization loop.

        ``mode`` is an updater or its name (updater.py); ``state`` is the
        updater's state before this step (the adaptive rule's per-type steps)."""
        missing = [t for t in self.types if t not in theta or t not in update_constant]
        if missing:
            raise ValueError(f"no gamma or update constant for type {missing[0]!r}")
        intent = self.extract(prompt)
        before = {t: float(theta[t]) for t in self.types}
        after, new_state, bound_notes = get_updater(mode).update(before, intent.marker, update_constant, state,
                                                                 gamma_min)
        note = "; ".join([intent.note] + bound_notes) if bound_notes else intent.note
        return Interpretation(intent.prompt, dict(intent.marker), before, after, note, new_state)
