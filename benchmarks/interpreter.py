"""Benchmark of the interpreter's intent extractor f_int.

Measures, with the same sentence model for both:

* the exact-marker accuracy of ChatMPC's extractor over the labelled prompts
  (tests/data/interpreter_prompts.tsv) and over two held-out sets in
  benchmarks/data/ that were never used for training;
* the same for the paper's extractor: k nearest neighbours over the twenty
  example prompts of its Table I (whole prompts, no placeholder), which knows
  only the types vase and toy and always picks one of its four classes;
* the model load time, the classifier start-up time (nothing cached, example
  embeddings cached, everything cached), and the time per prompt once loaded
  (median, p90).

Run:  python benchmarks/interpreter.py [--json PATH] [--model PATH_OR_NAME]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

from chatmpc_cli import interpreter as I  # noqa: E402
from chatmpc_cli.environment import load_environment  # noqa: E402

SETS = [
    ("labelled (tests)", ROOT / "tests" / "data" / "interpreter_prompts.tsv"),
    ("held-out 1", HERE / "data" / "heldout_prompts.tsv"),
    ("held-out 2", HERE / "data" / "heldout2_prompts.tsv"),
]


def read_set(path: Path):
    rows = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        env, prompt, marker = line.split("\t")
        where = env if env in ("A", "B") else path.parent / env
        types = load_environment(where).types
        rows.append((types, prompt, I.parse_marker(marker, types)))
    return rows


def paper_table():
    rows = []
    for line in (I.data_path("prompts") / "paper_table1.tsv").read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            prompt, marker = line.split("\t")
            rows.append((prompt, I.parse_marker(marker)))
    return rows


class PaperKNN:
    """The paper's f_int: embed the whole prompt, take the class of the nearest Table I prompts."""

    def __init__(self, embedder, k: int):
        import numpy as np

        self.np = np
        self.k = k
        self.embedder = embedder
        table = paper_table()
        self.markers = [m for _, m in table]
        self.E = embedder.encode([p for p, _ in table])

    def extract(self, prompt: str, types) -> dict:
        np = self.np
        e = self.embedder.encode([prompt])[0]
        sims = self.E @ e
        nearest = np.argsort(-sims)[: self.k]
        votes: dict[tuple, float] = {}
        for j in nearest:
            key = tuple(sorted(self.markers[j].items()))
            votes[key] = votes.get(key, 0.0) + 1.0 + 1e-6 * sims[j]  # ties go to the closer one
        best = dict(max(votes, key=votes.get))
        return {t: best.get(t, 0) for t in types}


def accuracy(predict, rows):
    ok = sum(1 for types, prompt, expected in rows if predict(prompt, types) == expected)
    return ok / len(rows) if rows else float("nan"), len(rows)


def percentile(values, q):
    values = sorted(values)
    k = (len(values) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(values) - 1)
    return values[lo] + (values[hi] - values[lo]) * (k - lo)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", type=Path, help="also write the results here")
    parser.add_argument("--model", default=None, help="SentenceTransformer folder or cached name")
    parser.add_argument("--repeat", type=int, default=3, help="timing passes over the labelled prompts")
    args = parser.parse_args(argv)

    t0 = time.perf_counter()
    embedder = I.load_embedder(args.model)
    load_s = time.perf_counter() - t0

    examples = I.load_examples()
    with tempfile.TemporaryDirectory() as cold:
        os.environ["CHATMPC_CACHE_DIR"] = cold
        t0 = time.perf_counter()
        I._example_embeddings(embedder, examples)          # nothing cached: embeds every example
        cold_s = time.perf_counter() - t0
        I._CLASSIFIERS.clear()
        t0 = time.perf_counter()
        I.Interpreter(("vase", "toy"), model=args.model).load()   # cached embeddings, classifier trained
        train_s = time.perf_counter() - t0
        I._CLASSIFIERS.clear()
        t0 = time.perf_counter()
        ours = I.Interpreter(("vase", "toy"), model=args.model).load()   # everything cached
        warm_s = time.perf_counter() - t0
        del os.environ["CHATMPC_CACHE_DIR"]

    interpreters: dict = {}

    def ours_predict(prompt, types):
        it = interpreters.setdefault(types, ours.with_types(types))
        return dict(it.extract(prompt).marker)

    knn = {k: PaperKNN(embedder, k) for k in (1, 5)}
    results = {"model": embedder.name, "sets": []}
    paper_types = ("vase", "toy")
    for name, path in SETS:
        rows = read_set(path)
        vase_toy = [r for r in rows if tuple(r[0]) == paper_types]
        entry = {"set": name, "file": str(path.relative_to(ROOT)), "prompts": len(rows),
                 "vase_toy_prompts": len(vase_toy)}
        entry["ours_all"], _ = accuracy(ours_predict, rows)
        entry["ours_vase_toy"], _ = accuracy(ours_predict, vase_toy)
        for k, model in knn.items():
            entry[f"knn{k}_vase_toy"], _ = accuracy(model.extract, vase_toy)
            # on other environments the paper's extractor names only vase/toy: all zeros there
            entry[f"knn{k}_all"], _ = accuracy(model.extract, rows)
        results["sets"].append(entry)

    rows = read_set(SETS[0][1])
    per_prompt = []
    for _ in range(args.repeat):
        for types, prompt, _ in rows:
            it = interpreters.setdefault(types, ours.with_types(types))
            t0 = time.perf_counter()
            it.extract(prompt)
            per_prompt.append((time.perf_counter() - t0) * 1000)
    knn_times = []
    for types, prompt, _ in rows:
        t0 = time.perf_counter()
        knn[1].extract(prompt, types)
        knn_times.append((time.perf_counter() - t0) * 1000)
    results["timing"] = {
        "model_load_s": load_s,
        "examples": len(examples),
        "classifier_start_uncached_s": cold_s,
        "classifier_train_s": train_s,
        "classifier_start_cached_s": warm_s,
        "ours_ms_median": statistics.median(per_prompt),
        "ours_ms_p90": percentile(per_prompt, 0.9),
        "knn_ms_median": statistics.median(knn_times),
        "knn_ms_p90": percentile(knn_times, 0.9),
    }

    from rich.console import Console
    from rich.table import Table

    console = Console()
    table = Table(title=f"Exact-marker accuracy (model: {Path(embedder.name).name})")
    for col in ("prompt set", "n (vase/toy)", "ours: all", "ours: vase/toy", "paper 1-NN: vase/toy",
                "paper 5-NN: vase/toy", "paper 1-NN: all"):
        table.add_column(col, justify="right" if col != "prompt set" else "left")
    def pct(x):
        return "-" if x != x else f"{x:.1%}"

    for e in results["sets"]:
        table.add_row(e["set"], f"{e['prompts']} ({e['vase_toy_prompts']})", pct(e["ours_all"]),
                      pct(e["ours_vase_toy"]), pct(e["knn1_vase_toy"]), pct(e["knn5_vase_toy"]),
                      pct(e["knn1_all"]))
    console.print(table)
    t = results["timing"]
    timing = Table(title="Time")
    timing.add_column("what")
    timing.add_column("time", justify="right")
    timing.add_row("load the sentence model (imports included)", f"{t['model_load_s']:.2f} s")
    timing.add_row(f"start the classifier, {t['examples']} examples not cached", f"{t['classifier_start_uncached_s']:.2f} s")
    timing.add_row("train the classifier (embeddings cached)", f"{t['classifier_train_s']:.2f} s")
    timing.add_row("start the classifier, embeddings and weights cached", f"{t['classifier_start_cached_s']:.2f} s")
    timing.add_row("ours, per prompt once loaded: median / p90",
                   f"{t['ours_ms_median']:.1f} / {t['ours_ms_p90']:.1f} ms")
    timing.add_row("paper 1-NN, per prompt: median / p90", f"{t['knn_ms_median']:.1f} / {t['knn_ms_p90']:.1f} ms")
    console.print(timing)
    console.print("paper k-NN 'all': it knows only vase and toy, so on other environments its marker is all zeros.")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=2) + "\n", encoding="utf-8")
        console.print(f"written: {args.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
