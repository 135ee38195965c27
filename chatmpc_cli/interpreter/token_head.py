"""The token head: a small network over the sentence model's token embeddings.

A sentence embedding (the mean over tokens) hardly moves when "don't" is added
or when "so far" becomes "so close"; the model's contextual token embeddings
do carry it.  The token head reads them with a bidirectional GRU (which can
learn where a negation's scope ends), pools the GRU's states with a learned
attention, and classifies [pooled states, mean token embedding] as away /
closer / none with a small MLP.  A few such networks trained from different
seeds are averaged.

It is trained offline on the example sentences and the phrase grammar
(``scripts/train_token_head.py``, torch); the weights (a few hundred KB) ship
in ``prompts/intents/token_head.npz`` together with the fingerprint of the
sentence model they were trained for.  Running them needs numpy only.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from ..blas import one_blas_thread

HIDDEN = 64
EPOCHS = 6
SEEDS = (0, 1, 2)
DROPOUT = 0.25            # on the token embeddings, while training
SMOOTHING = 0.1           # label smoothing: the grammar's labels are clean, real prompts are not
WEIGHT_DECAY = 1e-3
_PARAMS = ("ih_f", "hh_f", "bih_f", "bhh_f", "ih_b", "hh_b", "bih_b", "bhh_b", "att_w", "att_b",
           "w1", "b1", "w2", "b2")


def _sigmoid(x: np.ndarray) -> np.ndarray:
    return 0.5 * (1.0 + np.tanh(0.5 * x))


def _gru(X: np.ndarray, w_ih: np.ndarray, w_hh: np.ndarray, b_ih: np.ndarray, b_hh: np.ndarray) -> np.ndarray:
    """torch.nn.GRU's recurrence (gates r, z, n) over the rows of X; the states, one per row."""
    H = w_hh.shape[1]
    G = X @ w_ih.T + b_ih
    h = np.zeros(H, dtype=X.dtype)
    out = np.empty((X.shape[0], H), dtype=X.dtype)
    for t in range(X.shape[0]):
        g = w_hh @ h + b_hh
        r = _sigmoid(G[t, :H] + g[:H])
        z = _sigmoid(G[t, H:2 * H] + g[H:2 * H])
        n = np.tanh(G[t, 2 * H:] + r * g[2 * H:])
        h = (1.0 - z) * n + z * h
        out[t] = h
    return out


def _member_logits(p: dict[str, np.ndarray], X: np.ndarray) -> np.ndarray:
    fwd = _gru(X, p["ih_f"], p["hh_f"], p["bih_f"], p["bhh_f"])
    bwd = _gru(X[::-1], p["ih_b"], p["hh_b"], p["bih_b"], p["bhh_b"])[::-1]
    S = np.hstack([fwd, bwd])
    s = S @ p["att_w"] + p["att_b"]
    a = np.exp(s - s.max())
    a /= a.sum()
    z = np.concatenate([a @ S, X.mean(axis=0)])
    return np.tanh(z @ p["w1"].T + p["b1"]) @ p["w2"].T + p["b2"]


class TokenHead:
    """Averaged token-head networks; ``fingerprint`` names the sentence model, ``digest`` the training data."""

    def __init__(self, members: Sequence[dict[str, np.ndarray]], fingerprint: str, digest: str,
                 sentence_head: tuple[np.ndarray, np.ndarray] | None = None):
        self.members = [{k: np.asarray(m[k], dtype=np.float32) for k in _PARAMS} for m in members]
        self.fingerprint = fingerprint
        self.digest = digest
        self.sentence_head = sentence_head     # the sentence head's (coef, intercept), trained on the same examples
        self._stack = None

    def proba(self, tokens: Sequence[np.ndarray]) -> np.ndarray:
        """Class probabilities (rows in CLASSES order) of clauses given their token embeddings."""
        if not len(tokens):
            return np.zeros((0, 3))
        with one_blas_thread():   # on a busy machine several threads make these products ~20x slower
            return self._proba(tokens)

    def _proba(self, tokens: Sequence[np.ndarray]) -> np.ndarray:
        # all clauses, networks and directions at once: one matrix product per time step
        lengths = np.array([len(x) for x in tokens])
        B, T = len(tokens), int(lengths.max())
        W_in, W_hh, b_ih, b_hh = self._stacked
        K, H = W_hh.shape[0], W_hh.shape[2]
        X = np.concatenate([np.asarray(x, np.float32) for x in tokens])
        Gc = (X @ W_in).reshape(len(X), K, 3 * H) + b_ih       # every token, every network and direction
        G = np.zeros((K, B, T, 3 * H), np.float32)
        starts = np.concatenate([[0], np.cumsum(lengths)[:-1]])
        for i, (o, n_i) in enumerate(zip(starts, lengths)):
            block = Gc[o:o + n_i].transpose(1, 0, 2)
            G[0::2, i, :n_i] = block[0::2]
            G[1::2, i, :n_i] = block[1::2, ::-1]                # the backward direction reads the clause reversed
        mask = np.arange(T)[None, :] < lengths[:, None]
        mean = np.stack([X[o:o + n_i].mean(axis=0) for o, n_i in zip(starts, lengths)])
        h = np.zeros((K, B, H), np.float32)
        S = np.zeros((K, B, T, H), np.float32)
        for t in range(T):
            g = np.matmul(h, W_hh.transpose(0, 2, 1)) + b_hh[:, None]
            r = _sigmoid(G[:, :, t, :H] + g[..., :H])
            z = _sigmoid(G[:, :, t, H:2 * H] + g[..., H:2 * H])
            n = np.tanh(G[:, :, t, 2 * H:] + r * g[..., 2 * H:])
            h = (1.0 - z) * n + z * h
            S[:, :, t] = h
        for i, n_i in enumerate(lengths):              # the backward states in the clause's order
            S[1::2, i, :n_i] = S[1::2, i, :n_i][:, ::-1]
        out = np.zeros((B, 3))
        for k, p in enumerate(self.members):
            states = np.concatenate([S[2 * k], S[2 * k + 1]], axis=-1)          # B, T, 2H
            a = np.where(mask, states @ p["att_w"] + p["att_b"], -np.inf)
            a = np.exp(a - a.max(axis=1, keepdims=True))
            a /= a.sum(axis=1, keepdims=True)
            z = np.concatenate([np.einsum("bt,bth->bh", a, states), mean], axis=1)
            logits = np.tanh(z @ p["w1"].T + p["b1"]) @ p["w2"].T + p["b2"]
            e = np.exp(logits - logits.max(axis=1, keepdims=True))
            out += e / e.sum(axis=1, keepdims=True)
        return out / len(self.members)

    @property
    def _stacked(self):
        if self._stack is None:
            order = [(p, d) for p in self.members for d in ("f", "b")]
            W_in = np.concatenate([p[f"ih_{d}"].T for p, d in order], axis=1)          # D x (K * 3H)
            self._stack = (np.ascontiguousarray(W_in),) + tuple(
                np.stack([p[f"{name}_{d}"] for p, d in order]) for name in ("hh", "bih", "bhh"))
        return self._stack

    def save(self, path: Path) -> None:
        arrays = {f"m{k}_{name}": m[name].astype(np.float16) for k, m in enumerate(self.members) for name in _PARAMS}
        if self.sentence_head is not None:
            arrays["sentence_coef"], arrays["sentence_intercept"] = self.sentence_head
        np.savez(path, fingerprint=np.array(self.fingerprint), digest=np.array(self.digest), **arrays)

    @classmethod
    def load(cls, path: Path) -> "TokenHead":
        """Raises OSError, ValueError or KeyError when the file is missing or not a token head."""
        with np.load(path, allow_pickle=False) as f:
            count = len({k.split("_", 1)[0] for k in f.files if k.startswith("m")})
            members = [{name: f[f"m{k}_{name}"] for name in _PARAMS} for k in range(count)]
            if not members:
                raise ValueError(f"{path}: no networks in it")
            sentence = (f["sentence_coef"], f["sentence_intercept"]) if "sentence_coef" in f.files else None
            return cls(members, str(f["fingerprint"]), str(f["digest"]), sentence)


def train(tokens: Sequence[np.ndarray], labels: Sequence[int], fingerprint: str, digest: str,
          seeds: Sequence[int] = SEEDS, epochs: int = EPOCHS, progress: Callable[[str], None] | None = None,
          dropout: float = DROPOUT, smoothing: float = SMOOTHING, weight_decay: float = WEIGHT_DECAY) -> TokenHead:
    """Train one network per seed with torch (AdamW, class-balanced cross-entropy with label
    smoothing, input dropout)."""
    return TokenHead([_train_one(tokens, labels, seed, epochs, progress, dropout, smoothing, weight_decay)
                      for seed in seeds], fingerprint, digest)


def _train_one(tokens, labels, seed, epochs, progress, dropout, smoothing, weight_decay):
    import torch
    from torch import nn

    torch.manual_seed(seed)
    D = tokens[0].shape[1]

    class Net(nn.Module):
        def __init__(self):
            super().__init__()
            self.drop = nn.Dropout(dropout)
            self.rnn = nn.GRU(D, HIDDEN, batch_first=True, bidirectional=True)
            self.att = nn.Linear(2 * HIDDEN, 1)
            self.l1, self.l2 = nn.Linear(2 * HIDDEN + D, 64), nn.Linear(64, 3)

        def forward(self, X, mask):
            X = self.drop(X)
            S, _ = self.rnn(X)
            s = self.att(S).squeeze(-1).masked_fill(~mask, -1e9)
            a = torch.softmax(s, -1)
            mean = (X * mask.unsqueeze(-1)).sum(1) / mask.sum(1, keepdim=True)
            return self.l2(torch.tanh(self.l1(torch.cat([(a.unsqueeze(-1) * S).sum(1), mean], -1))))

    net = Net()
    opt = torch.optim.AdamW(net.parameters(), lr=2e-3, weight_decay=weight_decay)
    y = torch.tensor(np.asarray(labels))
    counts = np.bincount(y.numpy(), minlength=3).astype(np.float32)
    loss_fn = nn.CrossEntropyLoss(weight=torch.tensor(counts.sum() / (3 * np.maximum(counts, 1))),
                                  label_smoothing=smoothing)
    rng = np.random.default_rng(seed)
    order = np.arange(len(y))
    for epoch in range(epochs):
        rng.shuffle(order)
        net.train()
        for b in range(0, len(order), 64):
            idx = order[b:b + 64]
            X, M = _pad([tokens[i] for i in idx])
            loss = loss_fn(net(torch.from_numpy(X), torch.from_numpy(M)), y[idx])
            opt.zero_grad()
            loss.backward()
            opt.step()
        if progress:
            progress(f"seed {seed}: epoch {epoch + 1}/{epochs}, loss {float(loss.detach()):.3f}")
    r = net.rnn
    t = {n: v.detach().numpy() for n, v in r.named_parameters()}
    return {
        "ih_f": t["weight_ih_l0"], "hh_f": t["weight_hh_l0"], "bih_f": t["bias_ih_l0"], "bhh_f": t["bias_hh_l0"],
        "ih_b": t["weight_ih_l0_reverse"], "hh_b": t["weight_hh_l0_reverse"], "bih_b": t["bias_ih_l0_reverse"],
        "bhh_b": t["bias_hh_l0_reverse"], "att_w": net.att.weight.detach().numpy()[0],
        "att_b": net.att.bias.detach().numpy()[0], "w1": net.l1.weight.detach().numpy(),
        "b1": net.l1.bias.detach().numpy(), "w2": net.l2.weight.detach().numpy(), "b2": net.l2.bias.detach().numpy(),
    }


def _pad(arrays):
    T = max(len(a) for a in arrays)
    X = np.zeros((len(arrays), T, arrays[0].shape[1]), np.float32)
    M = np.zeros((len(arrays), T), bool)
    for i, a in enumerate(arrays):
        X[i, :len(a)] = a
        M[i, :len(a)] = True
    return X, M
