"""The classifier: clauses -> probabilities of away / closer / none.

Two experts, multiplied (a product of experts) and renormalised:

* the embedding head: a scikit-learn LogisticRegression on the sentence
  embedding of the clause with its negation words taken out, in a block for
  plain or for negated clauses, plus the negation flag (as setfit's
  ``SetFitModel(model_body, model_head=LogisticRegression)``, the body frozen);
* the polarity layer (``polarity.py``): when the clause's distance, care or
  contact words point one way, that class gets ``POLARITY_WEIGHT`` and the two
  others share the rest.

When the two disagree the product is split between two readings and the
interpreter asks (``extractor.py``).  The head is trained on the example
sentences at first start (about a second) and cached on disk with the
examples' embeddings, keyed by the model and the examples.
"""

from __future__ import annotations

import hashlib
from typing import Sequence

import numpy as np

from .embedding import Embedder, _cache_dir, _save
from .examples import CLASSES, _examples_digest
from .polarity import polarity
from .text import strip_negation

_CACHE_VERSION = "4"
POLARITY_WEIGHT = 0.9     # the polarity vote's share for the class it names
HEAD_C = 3.0              # inverse L2 strength of the logistic regression
HEAD_POWER = 0.5          # the head's probabilities are softened (its L2 fit is overconfident on few examples)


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

    def predict_proba(self, X: np.ndarray, texts: Sequence[str]) -> np.ndarray:
        """Class probabilities of clauses: their head input X and their text (for the polarity vote)."""
        P = self.head_proba(X) ** HEAD_POWER * polarity_votes(texts, self.weight)
        return P / P.sum(axis=1, keepdims=True)


_CLASSIFIERS: dict[tuple[str, str], IntentClassifier] = {}


def _trained_classifier(embedder: Embedder, examples: list[tuple[str, str]]) -> IntentClassifier:
    key = (embedder.name, _examples_digest(examples))
    clf = _CLASSIFIERS.get(key)
    if clf is not None:
        return clf
    path = _cache_dir() / f"classifier-{_cache_key(embedder, examples)}.npz"
    clf = IntentClassifier()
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
