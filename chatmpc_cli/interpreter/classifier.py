"""The classifier: clauses -> probabilities of away / closer / none.

Three experts, multiplied (a product of experts) and renormalised:

* the token head (``token_head.py``): a small bidirectional GRU with attention
  over the sentence model's token embeddings of the clause, which can learn
  negation scope; trained offline, shipped for the default model;
* the sentence head: a scikit-learn LogisticRegression on the sentence
  embedding of the clause with its negation words taken out, in a block for
  plain or for negated clauses, plus the negation flag (as setfit's
  ``SetFitModel(model_body, model_head=LogisticRegression)``, the body frozen);
* the polarity layer (``polarity.py``): when the clause's distance, care or
  contact words point one way, that class gets the polarity weight and the two
  others share the rest.

Both heads learn from the same examples: the hand-written clauses, the phrase
grammar's and the paper's.  When the experts disagree the product is split
between two readings and the interpreter asks (``extractor.py``).  The shipped
``prompts/intents/token_head.npz`` holds both heads' weights for the shipped
examples and the default model; with other examples the sentence head is
retrained at first start (cached on disk, keyed by the model and the
examples), and with another model the token head is left out.
"""

from __future__ import annotations

import hashlib
from pathlib import Path
from typing import Sequence

import numpy as np

from ..resources import data_path
from .embedding import Embedder, _cache_dir, _save
from .examples import CLASSES, _examples_digest
from .polarity import polarity
from .text import strip_negation
from .token_head import TokenHead

_CACHE_VERSION = "5"
POLARITY_WEIGHT = 0.9     # the polarity vote's share for the class it names (without the token head)
HEAD_C = 3.0              # inverse L2 strength of the logistic regression
HEAD_POWER = 0.5          # the head's probabilities are softened (its L2 fit is overconfident on few examples)
# with the token head (chosen on the dev sets): the exponents of the two heads and the polarity vote's share
TOKEN_POWER = 1.0
TOKEN_POWER_WITHOUT_CUE = 0.3     # clauses with no direction word: reasons, facts
SENTENCE_POWER = 0.7
TOKEN_POLARITY_WEIGHT = 0.97     # where the token head and the rules disagree, the rules were right 11 times in 12


def _cache_key(embedder: Embedder, examples: list[tuple[str, str]]) -> str:
    return hashlib.sha256(
        f"{_CACHE_VERSION}|{embedder.identity}|{_examples_digest(examples)}".encode()
    ).hexdigest()[:32]


def _example_embeddings(embedder: Embedder, examples: list[tuple[str, str]], use_cache: bool = True) -> np.ndarray:
    """Embeddings of the training clauses (negation stripped), cached on disk per
    model and example set: embedding them all takes a few seconds."""
    path = _cache_dir() / f"examples-{_cache_key(embedder, examples)}.npy"
    if use_cache:
        try:
            cached = np.load(path, allow_pickle=False)
            if cached.ndim == 2 and cached.shape[0] == len(examples):
                return cached.astype(np.float32)
        except (OSError, ValueError):
            pass
    emb = embedder.encode([strip_negation(t)[0] for t, _ in examples])
    if use_cache:
        _save(path, lambda f: np.save(f, emb, allow_pickle=False))
    return emb


def features(embeddings: np.ndarray, negated: Sequence[bool]) -> np.ndarray:
    """Head input: the embedding of the affirmative clause in the block for plain
    or for negated clauses, plus the negation flag."""
    E = np.asarray(embeddings, dtype=np.float64)
    n = np.asarray(negated, dtype=np.float64)[:, None]
    return np.hstack([E * (1.0 - n), E * n, n])


def polarity_votes(texts: Sequence[str], weight: float = POLARITY_WEIGHT) -> np.ndarray:
    """The polarity layer as probabilities (rows in CLASSES order); uniform where it has no vote."""
    V = np.full((len(texts), len(CLASSES)), 1.0 / len(CLASSES))
    for i, text in enumerate(texts):
        vote = polarity(text)
        if vote.sign or vote.content:
            V[i] = (1.0 - weight) / (len(CLASSES) - 1)
            V[i, CLASSES.index("away" if vote.sign < 0 else "closer" if vote.sign > 0 else "none")] = weight
    return V


class IntentClassifier:
    """The embedding head (scikit-learn) times the polarity vote."""

    def __init__(self, C: float = HEAD_C, weight: float = POLARITY_WEIGHT, classes: Sequence[str] = CLASSES):
        self.classes = tuple(classes)
        self.C = C
        self.weight = weight
        self.coef: np.ndarray | None = None
        self.intercept: np.ndarray | None = None
        self.token_head: TokenHead | None = None

    def fit(self, X: np.ndarray, labels: Sequence[str]) -> "IntentClassifier":
        from sklearn.linear_model import LogisticRegression   # only to train: a cached head needs numpy alone

        y = np.array([self.classes.index(label) for label in labels])
        head = LogisticRegression(C=self.C, class_weight="balanced", max_iter=3000).fit(np.asarray(X, float), y)
        return self.set_weights(head.coef_, head.intercept_)

    def set_weights(self, coef: np.ndarray, intercept: np.ndarray) -> "IntentClassifier":
        """A head trained before (read from the cache)."""
        self.coef = np.asarray(coef, dtype=np.float64)
        self.intercept = np.asarray(intercept, dtype=np.float64)
        return self

    def head_proba(self, X: np.ndarray) -> np.ndarray:
        """The multinomial logistic regression's probabilities (sklearn's predict_proba)."""
        if self.coef is None or self.intercept is None:
            raise RuntimeError("the classifier is not trained")
        Z = np.asarray(X, dtype=np.float64) @ self.coef.T + self.intercept
        Z -= Z.max(axis=1, keepdims=True)
        P = np.exp(Z)
        return P / P.sum(axis=1, keepdims=True)

    def predict_proba(self, X: np.ndarray, texts: Sequence[str], tokens: Sequence[np.ndarray] | None = None
                      ) -> np.ndarray:
        """Class probabilities of clauses: their sentence head input X, their text (for the
        polarity vote) and, for the token head, their token embeddings."""
        if self.token_head is not None and tokens is not None:
            V = polarity_votes(texts, TOKEN_POLARITY_WEIGHT)
            # without a direction word the clause is a reason or a fact ("it is made of thin glass"):
            # what the grammar taught the token head about those is narrow, so it counts for less
            cue = V.max(axis=1, keepdims=True) > 1.0 / len(CLASSES) + 1e-9
            power = np.where(cue, TOKEN_POWER, TOKEN_POWER_WITHOUT_CUE)
            P = self.head_proba(X) ** SENTENCE_POWER * self.token_head.proba(tokens) ** power * V
        else:
            P = self.head_proba(X) ** HEAD_POWER * polarity_votes(texts, self.weight)
        return P / P.sum(axis=1, keepdims=True)


_CLASSIFIERS: dict[tuple[str, str], IntentClassifier] = {}


def shipped_head_path() -> Path:
    return data_path("prompts") / "intents" / "token_head.npz"


def _shipped_head(embedder: Embedder, path: Path | None = None) -> TokenHead | None:
    """The shipped token head, when it was trained for this embedder's model."""
    fingerprint = getattr(embedder, "fingerprint", None)
    if fingerprint is None or not hasattr(embedder, "encode_tokens"):
        return None
    try:
        head = TokenHead.load(shipped_head_path() if path is None else path)
    except (OSError, ValueError, KeyError):
        return None
    return head if head.fingerprint == fingerprint else None


def _trained_classifier(embedder: Embedder, examples: list[tuple[str, str]]) -> IntentClassifier:
    digest = _examples_digest(examples)
    key = (embedder.name, digest)
    clf = _CLASSIFIERS.get(key)
    if clf is not None:
        return clf
    clf = IntentClassifier()
    clf.token_head = _shipped_head(embedder)
    if clf.token_head is not None and clf.token_head.digest == digest and clf.token_head.sentence_head:
        clf.set_weights(*clf.token_head.sentence_head)       # trained with it, for these examples
        _CLASSIFIERS[key] = clf
        return clf
    path = _cache_dir() / f"classifier-{_cache_key(embedder, examples)}.npz"
    try:
        with np.load(path, allow_pickle=False) as saved:
            coef, intercept = saved["coef"], saved["intercept"]
        if coef.ndim != 2 or coef.shape[0] != len(CLASSES) or intercept.shape != (len(CLASSES),):
            raise ValueError("stale")
        clf.set_weights(coef, intercept)
    except (OSError, ValueError, KeyError):
        E = _example_embeddings(embedder, examples)
        X = features(E, [strip_negation(t)[1] for t, _ in examples])
        clf.fit(X, [label for _, label in examples])
        _save(path, lambda f: np.savez(f, coef=clf.coef, intercept=clf.intercept))
    _CLASSIFIERS[key] = clf
    return clf
