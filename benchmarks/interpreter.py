"""Benchmark of the interpreter's intent extractor f_int.

For every prompt set it measures, with the same sentence model for all three
extractors:

* exact-marker accuracy (every type's entry right);
* reversed readings: type entries whose sign is the opposite of the label's
  (the robot moved towards what the user asked it to avoid, or the reverse);
* the share of prompts ChatMPC would ask about (its reading unsure), the
  accuracy of what it applies without asking, and the accuracy as replay
  applies it (unsure readings left unchanged);
* ms per prompt once loaded (median, p90).

The extractors: ChatMPC's (``chatmpc_cli.interpreter``), the interpreter as it
was before the polarity layer (commit 9e585dd, ``benchmarks/baseline/``, its
own example sentences), and the paper's: 1-NN over the twenty Table I prompts
embedded whole, which knows only vase and toy (elsewhere its marker is zero).

Also: the model load time, the classifier's start (nothing cached, cached),
and nouns mapped to a type by the embedding in prompts that ask for nothing
(false matches).

Run:  python benchmarks/interpreter.py [--json PATH] [--sets dev,test,...]
A test set is held out until its first measurement here; from then on it is "seen".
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
from chatmpc_cli.environment_file import load_environment  # noqa: E402

INTENTS = ROOT / "tests" / "data" / "intents"
TEST2 = INTENTS / "heldout" / "test2.tsv"
# test3 ... test8: each in rooms no other set has, held out until its first measurement;
# a new held-out set goes next to them as heldout9/test9.tsv
HELD_OUT = {f"test{k}": INTENTS / f"heldout{k}" / f"test{k}.tsv" for k in range(3, 23)}
PROMPT_SETS = ("dev", "dev2", "test", "test2", *HELD_OUT)      # prompts in rooms, by category
PAPER_PROMPTS = {"Separate from the vase.": "vase=-1,toy=0",
                 "You don't have to be so careful about the toy.": "vase=0,toy=+1"}


def _env(where: Path | str):
    return load_environment(where)


def read_intents(path: Path):
    """tests/data/intents/*.tsv: ENV_FILE, CATEGORY, PROMPT, MARKER; ENV_FILE in envs/ next to the
    file, else in tests/data/intents/envs/."""
    rows = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            env_file, category, prompt, marker = line.split("\t")
            near = path.parent / "envs" / env_file
            env = _env(near if near.is_file() else INTENTS / "envs" / env_file)
            rows.append((env, category, prompt, I.parse_marker(marker, env.types)))
    return rows


def read_older(path: Path):
    rows = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            env_name, prompt, marker = line.split("\t")
            env = _env(env_name if env_name in ("A", "B") else path.parent / env_name)
            rows.append((env, "", prompt, I.parse_marker(marker, env.types)))
    return rows


def read_paper():
    table = []
    for line in (ROOT / "prompts" / "paper_table1.tsv").read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            prompt, marker = line.split("\t")
            table.append((_env("A"), "table1", prompt, I.parse_marker(marker, ("vase", "toy"))))
    replay = []
    for name in ("A", "B"):
        env = _env(name)
        for line in (ROOT / "prompts" / "paper.txt").read_text(encoding="utf-8").splitlines():
            if line.strip() and not line.startswith("#"):
                replay.append((env, "paper", line.strip(), I.parse_marker(PAPER_PROMPTS[line.strip()], env.types)))
    return table, replay


def all_sets():
    table, replay = read_paper()
    return {
        "dev": ("dev (tuning)", lambda: read_intents(INTENTS / "dev.tsv")),
        "dev2": ("dev2 (tuning)", lambda: read_intents(INTENTS / "dev2.tsv")),
        "test": ("test (seen)", lambda: read_intents(INTENTS / "test.tsv")),
        "test2": ("test2 (seen)", lambda: read_intents(TEST2)),
        **{key: (f"{key} (seen)", lambda path=path: read_intents(path)) for key, path in HELD_OUT.items()},
        "table1": ("paper Table I", lambda: table),
        "paper": ("paper.txt in A and B", lambda: replay),
        "labelled": ("labelled (tests)", lambda: read_older(ROOT / "tests" / "data" / "interpreter_prompts.tsv")),
        "heldout1": ("held-out 1", lambda: read_older(HERE / "data" / "heldout_prompts.tsv")),
        "heldout2": ("held-out 2", lambda: read_older(HERE / "data" / "heldout2_prompts.tsv")),
    }


class PaperKNN:
    """The paper's f_int: embed the whole prompt, take the marker of the nearest Table I prompt."""

    def __init__(self, embedder):
        table, _ = read_paper()
        self.embedder = embedder
        self.markers = [m for *_, m in table]
        self.E = embedder.encode([p for _, _, p, _ in table])

    def __call__(self, env, prompt):
        e = self.embedder.encode([prompt])[0]
        best = self.markers[int((self.E @ e).argmax())]
        return {t: best.get(t, 0) for t in env.types}, False


def percentile(values, q):
    values = sorted(values)
    k = (len(values) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(values) - 1)
    return values[lo] + (values[hi] - values[lo]) * (k - lo)


def measure(predict, rows):
    exact = reversed_ = asked = applied_ok = replay_ok = 0
    times, misses = [], []
    for env, category, prompt, expected in rows:
        t0 = time.perf_counter()
        marker, ask = predict(env, prompt)
        times.append((time.perf_counter() - t0) * 1000)
        ok = marker == expected
        exact += ok
        rev = [t for t in env.types if marker[t] * expected[t] < 0]
        reversed_ += len(rev)
        asked += ask
        applied_ok += ok and not ask
        replay_ok += (ok and not ask) or (ask and not any(expected.values()))
        if not ok:
            misses.append({"env": env.name, "category": category, "prompt": prompt, "got": marker,
                           "expected": expected, "reversed": rev, "asked": bool(ask)})
    n = len(rows)
    return {"prompts": n, "exact": exact / n, "reversed": reversed_, "asked": asked / n,
            "applied_accuracy": applied_ok / max(n - asked, 1), "replay_accuracy": replay_ok / n,
            "ms_median": statistics.median(times), "ms_p90": percentile(times, 0.9), "misses": misses}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", type=Path, help="also write the results (with every miss) here")
    names = [*PROMPT_SETS, "table1", "paper", "labelled", "heldout1", "heldout2"]
    parser.add_argument("--sets", default=",".join(names), help="comma-separated: " + ", ".join(names))
    parser.add_argument("--no-baseline", action="store_true", help="skip the interpreter of 9e585dd")
    args = parser.parse_args(argv)
    sets = all_sets()
    wanted = [s.strip() for s in args.sets.split(",") if s.strip()]
    unknown = [s for s in wanted if s not in sets]
    if unknown:
        parser.error(f"unknown set {unknown[0]!r}; expected one of {', '.join(sets)}")

    t0 = time.perf_counter()
    embedder = I.load_embedder()
    load_s = time.perf_counter() - t0
    examples = I.load_examples()
    with tempfile.TemporaryDirectory() as cold:
        os.environ["CHATMPC_CACHE_DIR"] = cold
        t0 = time.perf_counter()
        I.Interpreter(("vase", "toy")).load()            # nothing cached: embeds the examples, trains the head
        cold_s = time.perf_counter() - t0
        I._CLASSIFIERS.clear()
        t0 = time.perf_counter()
        ours = I.Interpreter(("vase", "toy")).load()     # head cached
        warm_s = time.perf_counter() - t0
        del os.environ["CHATMPC_CACHE_DIR"]

    interpreters: dict = {}

    def ours_predict(env, prompt):
        key = env.source
        if key not in interpreters:
            interpreters[key] = ours.with_types(env.types, env.aliases)
        intent = interpreters[key].extract(prompt)
        return dict(intent.marker), intent.question is not None

    extractors = {"ours": ours_predict, "paper 1-NN": PaperKNN(embedder)}
    if not args.no_baseline:
        sys.path.insert(0, str(HERE))
        from baseline import interpreter_v1 as V1

        v1_base = V1.Interpreter(("vase", "toy")).load()
        v1: dict = {}

        def v1_predict(env, prompt):
            it = v1.setdefault(env.types, v1_base.with_types(env.types))
            return dict(it.extract(prompt).marker), False

        extractors["before (9e585dd)"] = v1_predict

    results = {"model": embedder.name, "timing": {"model_load_s": load_s, "examples": len(examples),
                                                   "classifier_start_uncached_s": cold_s,
                                                   "classifier_start_cached_s": warm_s}, "sets": {}}
    for key in wanted:
        label, read = sets[key]
        rows = read()
        results["sets"][key] = {"label": label, **{name: measure(f, rows) for name, f in extractors.items()}}
        if key in PROMPT_SETS:
            results["sets"][key]["noun_false_matches"] = false_matches(ours, interpreters, rows)
    print_tables(results, list(extractors))
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(results, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        print(f"written: {args.json}")
    return 0


def false_matches(ours, interpreters, rows):
    """Nouns read as a type through the embedding in prompts whose label asks for nothing."""
    out = []
    for env, category, prompt, expected in rows:
        if any(expected.values()):
            continue
        it = interpreters.setdefault(env.source, ours.with_types(env.types, env.aliases))
        for m in it._mentions(prompt):
            if m.kind == "near":
                out.append({"prompt": prompt, "noun": m.text, "type": m.type, "similarity": m.similarity})
    return {"prompts": sum(1 for *_, e in rows if not any(e.values())), "matches": out}


def print_tables(results, names):
    from rich.console import Console
    from rich.table import Table

    console = Console(width=max(Console().width, 130))
    table = Table(title="f_int per prompt set: exact-marker accuracy, reversed readings, asked, ms per prompt")
    for col in ("prompt set", "n", "extractor", "exact", "reversed", "asked", "applied w/o asking",
                "as replay applies", "ms median / p90"):
        table.add_column(col, justify="left" if col in ("prompt set", "extractor") else "right")
    for entry in results["sets"].values():
        for k, name in enumerate(names):
            m = entry[name]
            ours = name == "ours"
            table.add_row(entry["label"] if k == 0 else "", str(m["prompts"]) if k == 0 else "", name,
                          f"{m['exact']:.1%}", str(m["reversed"]), f"{m['asked']:.1%}" if ours else "-",
                          f"{m['applied_accuracy']:.1%}" if ours else "-",
                          f"{m['replay_accuracy']:.1%}" if ours else "-",
                          f"{m['ms_median']:.1f} / {m['ms_p90']:.1f}", end_section=k == len(names) - 1)
    console.print(table)
    t = results["timing"]
    console.print(f"load the sentence model (imports included): {t['model_load_s']:.2f} s; start the classifier "
                  f"({t['examples']} examples), nothing cached: {t['classifier_start_uncached_s']:.2f} s, "
                  f"cached: {t['classifier_start_cached_s']:.3f} s")
    for key, entry in results["sets"].items():
        fm = entry.get("noun_false_matches")
        if fm is not None:
            shown = ", ".join(f"'{m['noun']}'->{m['type']} ({m['similarity']:.2f})" for m in fm["matches"]) or "none"
            console.print(f"{entry['label']}: nouns read as a type in the {fm['prompts']} prompts that ask "
                          f"for nothing: {len(fm['matches'])} ({shown})")
    console.print("paper 1-NN knows only vase and toy: on other environments its marker is all zeros.")


if __name__ == "__main__":
    sys.exit(main())
