"""Train the interpreter's token head and write prompts/intents/token_head.npz.

The head (chatmpc_cli/interpreter/token_head.py) learns away / closer / none from
the sentence model's token embeddings of the example clauses: prompts/intents/
away.txt, closer.txt, none.txt, the phrase grammar grammar.txt and the paper's
Table I (chatmpc_cli.interpreter.load_examples).  It never sees an evaluation set.
Run it after changing the examples or to train for another sentence model:

    python scripts/train_token_head.py [--model PATH] [--out FILE] [--seeds 0,1,2] [--epochs 20]

Deterministic for a given torch build and thread count: seeds fix the initialisation and
the order (the shipped file: the defaults, CHATMPC_TORCH_THREADS=1, about five minutes on
two busy cores).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from chatmpc_cli.interpreter import CLASSES, load_embedder, load_examples, strip_negation  # noqa: E402
from chatmpc_cli.interpreter.classifier import IntentClassifier, features  # noqa: E402
from chatmpc_cli.interpreter.examples import _examples_digest  # noqa: E402
from chatmpc_cli.interpreter.token_head import DROPOUT, EPOCHS, SEEDS, SMOOTHING, WEIGHT_DECAY, train  # noqa: E402


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", help="a SentenceTransformer folder (default: all-MiniLM-L6-v2)")
    parser.add_argument("--out", type=Path, default=ROOT / "prompts" / "intents" / "token_head.npz")
    parser.add_argument("--seeds", default=",".join(map(str, SEEDS)))
    parser.add_argument("--epochs", type=int, default=EPOCHS)
    parser.add_argument("--dropout", type=float, default=DROPOUT)
    parser.add_argument("--smoothing", type=float, default=SMOOTHING)
    parser.add_argument("--weight-decay", type=float, default=WEIGHT_DECAY)
    parser.add_argument("--cache", type=Path, help="keep the examples' embeddings in this file for the next run")
    args = parser.parse_args(argv)
    try:
        seeds = [int(s) for s in args.seeds.split(",") if s.strip()]
    except ValueError:
        parser.error(f"--seeds: expected integers separated by commas, got {args.seeds!r}")
    if not seeds or args.epochs < 1:
        parser.error("need at least one seed and one epoch")
    embedder = load_embedder(args.model)
    if embedder.fingerprint is None:
        parser.error("the model has no folder to fingerprint")
    examples = load_examples()
    t0 = time.perf_counter()
    texts = [text for text, _ in examples]
    stripped = [strip_negation(text) for text in texts]
    unique = list(dict.fromkeys(texts + [t for t, _ in stripped]))
    E, tokens = _embedded(embedder, unique, args.cache)
    row = {t: i for i, t in enumerate(unique)}
    print(f"{len(examples)} example clauses embedded in {time.perf_counter() - t0:.0f} s", flush=True)
    labels = [label for _, label in examples]
    sentence = IntentClassifier().fit(features(E[[row[t] for t, _ in stripped]], [n for _, n in stripped]), labels)
    head = train([tokens[row[t]] for t in texts], [CLASSES.index(label) for label in labels], embedder.fingerprint,
                 _examples_digest(examples), seeds=seeds, epochs=args.epochs,
                 progress=lambda line: print(line, flush=True), dropout=args.dropout, smoothing=args.smoothing,
                 weight_decay=args.weight_decay)
    head.sentence_head = (sentence.coef, sentence.intercept)
    head.save(args.out)
    print(f"written: {args.out} ({args.out.stat().st_size // 1024} KB, {len(seeds)} networks)")
    return 0


def _embedded(embedder, texts, cache):
    """Sentence and token embeddings of the texts; those of texts already in the cache file are read back."""
    import numpy as np

    known: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    if cache is not None and cache.is_file():
        with np.load(cache, allow_pickle=False) as f:
            if str(f["fingerprint"]) == embedder.fingerprint:
                parts = np.split(f["tokens"], np.cumsum(f["lengths"])[:-1])
                known = {t: (e, tok) for t, e, tok in zip(f["texts"].tolist(), f["E"], parts)}
    missing = [t for t in dict.fromkeys(texts) if t not in known]
    if missing:
        E, tokens = embedder.encode_tokens(missing)
        known.update({t: (e, tok.astype(np.float16)) for t, e, tok in zip(missing, E, tokens)})
        if cache is not None:
            keys = list(known)
            np.savez(cache, fingerprint=np.array(embedder.fingerprint), texts=np.array(keys),
                     E=np.stack([known[t][0] for t in keys]), lengths=np.array([len(known[t][1]) for t in keys]),
                     tokens=np.concatenate([known[t][1] for t in keys]))
    return np.stack([known[t][0] for t in texts]), [known[t][1].astype(np.float32) for t in texts]


if __name__ == "__main__":
    sys.exit(main())
