"""The embedding classifier: sentence embeddings of clauses -> away / closer / none."""

from __future__ import annotations

import hashlib
from typing import Sequence

import numpy as np

from .embedding import Embedder, _cache_dir, _save
from .examples import CLASSES, _examples_digest
from .text import strip_negation

_CACHE_VERSION = "3"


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
    """Classifier input: the embedding of the affirmative clause in the block for
    plain or for negated clauses, plus the negation flag."""
    E = np.asarray(embeddings, dtype=np.float64)
    n = np.asarray(negated, dtype=np.float64)[:, None]
    return np.hstack([E * (1.0 - n), E * n, n])


class IntentClassifier:
    """Sentence-embedding classifier: the average of a multinomial logistic regression
    (L2-regularised, classes balanced) and a k-nearest-neighbour vote among the
    example clauses of the same polarity (negated or not)."""

    def __init__(self, l2: float = 3e-5, k: int = 7, classes: Sequence[str] = CLASSES):
        self.l2 = l2
        self.k = k
        self.classes = tuple(classes)
        self.W: np.ndarray | None = None
        self.b: np.ndarray | None = None
        self._X: np.ndarray | None = None
        self._Y: np.ndarray | None = None

    def fit(self, X: np.ndarray, labels: Sequence[str]) -> "IntentClassifier":
        from scipy.optimize import minimize

        X = np.asarray(X, dtype=np.float64)
        y = np.array([self.classes.index(label) for label in labels])
        n, dim = X.shape
        k = len(self.classes)
        Y = np.eye(k)[y]
        counts = Y.sum(axis=0)
        weights = (n / (k * np.maximum(counts, 1)))[y]  # balance the classes

        def loss(params):
            W = params[: dim * k].reshape(dim, k)
            b = params[dim * k:]
            Z = X @ W + b
            Z -= Z.max(axis=1, keepdims=True)
            P = np.exp(Z)
            P /= P.sum(axis=1, keepdims=True)
            ll = -np.sum(weights * np.log(np.maximum(np.sum(P * Y, axis=1), 1e-300))) / n
            G = (P - Y) * weights[:, None] / n
            gW = X.T @ G + self.l2 * W
            gb = G.sum(axis=0)
            return ll + 0.5 * self.l2 * np.sum(W * W), np.concatenate([gW.ravel(), gb])

        res = minimize(loss, np.zeros(dim * k + k), jac=True, method="L-BFGS-B", options={"maxiter": 500})
        self.W = res.x[: dim * k].reshape(dim, k)
        self.b = res.x[dim * k:]
        self._X, self._Y = X, Y
        return self

    def predict_proba(self, X: np.ndarray) -> np.ndarray:
        if self.W is None or self._X is None or self._Y is None:
            raise RuntimeError("the classifier is not trained")
        X = np.asarray(X, dtype=np.float64)
        Z = X @ self.W + self.b
        Z -= Z.max(axis=1, keepdims=True)
        P = np.exp(Z)
        P /= P.sum(axis=1, keepdims=True)
        # neighbours: cosine similarity of the embedding blocks (zero across polarities),
        # examples of the same polarity first
        same = X[:, -1:] == self._X[:, -1][None, :]
        S = X[:, :-1] @ self._X[:, :-1].T + 10.0 * same
        k = min(self.k, S.shape[1])
        nearest = np.argpartition(-S, k - 1, axis=1)[:, :k]
        votes = self._Y[nearest].mean(axis=1)
        return 0.5 * P + 0.5 * votes


_CLASSIFIERS: dict[tuple[str, str], IntentClassifier] = {}


def _trained_classifier(embedder: Embedder, examples: list[tuple[str, str]]) -> IntentClassifier:
    key = (embedder.name, _examples_digest(examples))
    clf = _CLASSIFIERS.get(key)
    if clf is not None:
        return clf
    E = _example_embeddings(embedder, examples)
    X = features(E, [strip_negation(t)[1] for t, _ in examples])
    labels = [label for _, label in examples]
    path = _cache_dir() / f"classifier-{_cache_key(embedder, examples)}.npz"
    clf = IntentClassifier()
    try:
        with np.load(path, allow_pickle=False) as saved:
            clf.W, clf.b = saved["W"], saved["b"]
        if clf.W.shape != (X.shape[1], len(CLASSES)):
            raise ValueError("stale")
        clf._X, clf._Y = X, np.eye(len(CLASSES))[[CLASSES.index(label) for label in labels]]
    except (OSError, ValueError, KeyError):
        clf.fit(X, labels)
        _save(path, lambda f: np.savez(f, W=clf.W, b=clf.b))
    _CLASSIFIERS[key] = clf
    return clf
