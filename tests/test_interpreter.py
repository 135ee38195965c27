"""The intent extractor f_int: type detection, clause splitting, the classifier on the real
sentence model (accuracy over the labelled prompts), notes, errors and the model cache."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from chatmpc_cli import interpreter as I
from chatmpc_cli.environment_file import load_environment
from chatmpc_cli.interpreter import (
    Interpreter,
    ModelError,
    PromptError,
    check_prompt,
    find_mentions,
    load_embedder,
    load_examples,
    parse_marker,
    split_units,
)
from chatmpc_cli.interpreter.reading import below

DATA = Path(__file__).resolve().parent / "data"
PAPER = ("vase", "toy")


def environment(name: str):
    return load_environment(name if name in ("A", "B") else DATA / name)


def labelled_prompts():
    rows = []
    for line in (DATA / "interpreter_prompts.tsv").read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            env, prompt, marker = line.split("\t")
            rows.append((env, prompt, parse_marker(marker)))
    return rows


@pytest.fixture(scope="session")
def real():
    """The default sentence model, loaded once for the whole test session."""
    return Interpreter(PAPER).load()


# ------------------------------------------------------------------ plumbing


def test_importing_the_interpreter_does_not_import_torch():
    code = "import sys, chatmpc_cli.interpreter; print('torch' in sys.modules, 'sentence_transformers' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]


@pytest.mark.parametrize(
    "prompt, message",
    [
        ("", "empty"),
        ("   \t  ", "empty"),
        ("x" * 100_000, "too long"),
        ("stay\x00 away", "control character"),
        ("stay\x1b[31m away", "control character"),
        (None, "must be text"),
    ],
)
def test_bad_prompts_raise_prompt_error(prompt, message):
    with pytest.raises(PromptError, match=message) as info:
        check_prompt(prompt)
    assert "\n" not in str(info.value)


def test_good_prompt_is_stripped():
    assert check_prompt("  Stay away from the vase.\n") == "Stay away from the vase."


def mention_types(text, types=PAPER):
    return [(m.type, m.text) for m in find_mentions(text, types)]


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Watch the vaze!", [("vase", "vaze")]),
        ("the vsae and the toys", [("vase", "vsae"), ("toy", "toys")]),
        ("In any case keep to the base of the hill", []),    # real words are never read as typos
        ("Vases everywhere", [("vase", "Vases")]),
        ("the toy's wheel", [("toy", "toy's")]),
    ],
)
def test_type_mentions_tolerate_plurals_and_typos(text, expected):
    assert mention_types(text) == expected


def test_multi_word_types_whole_or_by_their_last_word():
    types = ("cat", "glass table")
    assert mention_types("Mind the glass table", types) == [("glass table", "glass table")]
    assert mention_types("Mind the glas tabel", types) == [("glass table", "glas tabel")]
    assert mention_types("Keep off the table", types) == [("glass table", "table")]
    assert mention_types("You can pass the trashcan", ("trash can",)) == [("trash can", "trashcan")]
    assert mention_types("You can get closer, it can wait", ("trash can",)) == []   # the verb "can"


def test_words_for_every_obstacle_name_all_types():
    assert sorted(t for t, _ in mention_types("Keep away from everything")) == ["toy", "vase"]


def test_one_sentence_about_two_types_gives_two_units():
    units, _ = split_units("Stay away from the vase, but you can get closer to the toy", PAPER)
    assert [(u.text, u.types) for u in units] == [
        ("Stay away from the object", ("vase",)),
        ("you can get closer to the object", ("toy",)),
    ]


def test_a_list_of_types_shares_one_clause():
    units, _ = split_units("Both the vase and the toy need more room.", PAPER)
    assert [(u.text, u.types) for u in units] == [("Both the object need more room", ("vase", "toy"))]
    units, _ = split_units("Keep away from the vase and the toy.", PAPER)
    assert [u.types for u in units] == [("vase", "toy")]


def test_a_clause_without_a_type_belongs_to_its_neighbour():
    units, _ = split_units("The vase is fragile, so keep away from it.", PAPER)
    assert [(u.types, u.parts) for u in units] == [(("vase",), ("The object is fragile", "so keep away from it"))]
    units, _ = split_units("Be careful, the vase breaks easily.", PAPER)
    assert [u.types for u in units] == [("vase",)]


def test_no_type_no_unit():
    assert split_units("Hello, how are you?", PAPER)[0] == []


def test_negation_is_stripped_and_flagged():
    assert I.strip_negation("Don't go near the object") == ("go near the object", True)
    assert I.strip_negation("You needn't worry") == ("You need worry", True)
    assert I.strip_negation("Keep away") == ("Keep away", False)


def test_examples_are_readable_files_with_a_placeholder():
    folder = I.data_path("prompts")
    for label in I.CLASSES:
        assert (folder / "intents" / f"{label}.txt").is_file()
    examples = load_examples()
    labels = {label for _, label in examples}
    assert labels == set(I.CLASSES)
    assert all("{obj}" not in text for text, _ in examples)
    assert ("Please separate from the object", "away") in examples          # the paper's Table I
    assert ("You do not need to care about the object", "closer") in examples


def test_labelled_prompts_are_not_training_sentences():
    """Never a hand-written example; the grammar's short generic clauses ("watch the object")
    coincide by nature, its clauses of nine words or more never."""
    hand = {" ".join(t.lower().strip(".!?").split()) for t, _ in load_examples(grammar=False)}
    grammar = {" ".join(t.lower().strip(".!?").split()) for t, _ in load_examples()} - hand
    for env, prompt, _ in labelled_prompts():
        units, _ = split_units(prompt, environment(env).types)
        if len(units) == 1 and len(units[0].parts) == 1 and len(units[0].types) == 1:
            text = " ".join(units[0].text.lower().strip(".!?").split())
            assert text not in hand, prompt
            assert len(text.split()) < 9 or text not in grammar, prompt


def test_labelled_set_covers_the_required_cases():
    rows = labelled_prompts()
    assert len(rows) >= 150
    envs = {env for env, _, _ in rows}
    assert {"kitchen.yaml", "garden.yaml"} <= envs
    assert sum(1 for *_, m in rows if not any(m.values())) >= 15          # nothing to change
    assert sum(1 for *_, m in rows if sum(v != 0 for v in m.values()) == 2) >= 15  # two types at once
    assert sum(1 for _, p, _ in rows if "n't" in p or "not " in p.lower() or "never" in p.lower()) >= 20


# ---------------------------------------------------------- the model loader


def test_default_model_is_a_sentence_transformer_folder():
    path = I.default_model_path()
    assert (path / "modules.json").is_file()


def test_a_folder_that_is_not_a_model_is_a_model_error(tmp_path):
    with pytest.raises(ModelError, match="not a SentenceTransformer model"):
        load_embedder(tmp_path)
    (tmp_path / "file.txt").write_text("x")
    with pytest.raises(ModelError, match="it is a file"):
        load_embedder(tmp_path / "file.txt")
    with pytest.raises(ModelError, match="no such model folder"):
        load_embedder(tmp_path / "missing")


def test_a_broken_model_folder_is_a_model_error(tmp_path):
    (tmp_path / "modules.json").write_text("not json")
    with pytest.raises(ModelError, match="cannot load") as info:
        load_embedder(tmp_path)
    assert "\n" not in str(info.value)


# ------------------------------------------------------ with a fake embedder


class CountingEmbedder:
    """Bag-of-letters vectors: enough to exercise caching and plumbing, not for accuracy."""

    name = "fake-letters"
    identity = "fake-letters-v1"

    def __init__(self):
        self.calls = 0

    def encode(self, sentences):
        self.calls += len(sentences)
        out = np.zeros((len(sentences), 26), dtype=np.float32)
        for i, s in enumerate(sentences):
            for ch in s.lower():
                if "a" <= ch <= "z":
                    out[i, ord(ch) - 97] += 1
        return out / np.maximum(np.linalg.norm(out, axis=1, keepdims=True), 1e-9)


def test_example_embeddings_are_cached_on_disk(tmp_path, monkeypatch):
    monkeypatch.setenv("CHATMPC_CACHE_DIR", str(tmp_path))
    fake = CountingEmbedder()
    examples = load_examples()
    first = I._example_embeddings(fake, examples)
    assert fake.calls == len(examples) and list(tmp_path.glob("examples-*.npy"))
    second = I._example_embeddings(fake, examples)
    assert fake.calls == len(examples)                      # read back, not embedded again
    np.testing.assert_array_equal(first, second)
    I._example_embeddings(fake, examples[:-1])              # other examples: another key
    assert fake.calls == 2 * len(examples) - 1


def test_interpret_returns_frozen_record_with_theta_before_and_after(tmp_path, monkeypatch):
    monkeypatch.setenv("CHATMPC_CACHE_DIR", str(tmp_path))
    it = Interpreter(PAPER, embedder=CountingEmbedder())
    result = it.interpret("Hello there", {"vase": 0.4, "toy": 0.4}, {"vase": 2.0, "toy": 2.0})
    assert result.marker == {"vase": 0, "toy": 0}
    assert result.gamma_before == result.gamma_after == {"vase": 0.4, "toy": 0.4}
    assert "no change" in result.note and "vase, toy" in result.note
    with pytest.raises(Exception):
        result.note = "x"
    with pytest.raises(ValueError, match="no gamma"):
        it.interpret("Hello", {"vase": 0.4}, {"vase": 2.0})


def test_interpreter_rejects_bad_types():
    with pytest.raises(ValueError):
        Interpreter(())
    with pytest.raises(ValueError, match="repeat"):
        Interpreter(("vase", "Vase"))


# -------------------------------------------------------- the real model


@pytest.mark.slow
def test_accuracy_over_the_labelled_prompts(real):
    rows = labelled_prompts()
    interpreters = {}
    wrong = []
    for env, prompt, expected in rows:
        types = environment(env).types
        it = interpreters.setdefault(types, real.with_types(types))
        got = dict(it.extract(prompt).marker)
        if got != expected:
            wrong.append(f"{prompt!r}: got {got}, expected {expected}")
    accuracy = 1 - len(wrong) / len(rows)
    print(f"\nexact-marker accuracy: {accuracy:.1%} over {len(rows)} prompts")
    for line in wrong:
        print("  wrong:", line)
    assert accuracy >= 0.95


@pytest.mark.slow
def test_paper_prompts_and_theta_sequence(real):
    theta = {"vase": 0.4, "toy": 0.4}
    d = {"vase": 2.0, "toy": 2.0}
    first = real.interpret("Separate from the vase.", theta, d)
    assert first.marker == {"vase": -1, "toy": 0}
    assert first.gamma_after == pytest.approx({"vase": 0.2, "toy": 0.4})
    second = real.interpret("You don't have to be so careful about the toy.", first.gamma_after, d)
    assert second.marker == {"vase": 0, "toy": +1}
    assert second.gamma_after == pytest.approx({"vase": 0.2, "toy": 0.8})


@pytest.mark.slow
@pytest.mark.parametrize(
    "prompt, expected",
    [
        ("You nearly bumped into the vase!", {"vase": -1, "toy": 0}),
        ("You're giving the toy too much space", {"vase": 0, "toy": +1}),
        ("Don't go near the vase", {"vase": -1, "toy": 0}),
        ("Don't bother keeping away from the toy", {"vase": 0, "toy": +1}),
        ("Stay away from the vase, but you can get closer to the toy", {"vase": -1, "toy": +1}),
        ("Stay away from the vaze.", {"vase": -1, "toy": 0}),
    ],
)
def test_the_hard_cases(real, prompt, expected):
    assert real.extract(prompt).marker == expected


@pytest.mark.slow
@pytest.mark.parametrize("prompt", ["Hello", "What time is it?", "Keep away from the lamp.", "The vase is blue."])
def test_nothing_to_change_gives_zeros_and_a_note(real, prompt):
    intent = real.extract(prompt)
    assert intent.marker == {"vase": 0, "toy": 0}
    assert intent.note.startswith("no change")


@pytest.mark.slow
def test_typo_is_reported_in_the_note(real):
    assert "read 'vaze' as vase" in real.extract("Stay away from the vaze.").note


@pytest.mark.slow
def test_low_confidence_asks_and_says_why(real):
    strict = Interpreter(PAPER, threshold=1.0).load()
    intent = strict.extract("Keep away from the vase")
    assert intent.marker == {"vase": -1, "toy": 0}             # the reading it would apply ...
    assert intent.question == "Keep further from the vase?"   # ... once confirmed
    assert 0.99 < intent.confidence < 1.0
    assert f"confidence {below(intent.confidence, 1.0)}" in intent.note and "< 1.000" in intent.note


@pytest.mark.slow
def test_other_types_reuse_the_loaded_model(real):
    kitchen = Interpreter(("cat", "glass table"))
    kitchen.load()
    assert kitchen._embedder is real._embedder
    assert kitchen.extract("Watch out for the glass table!").marker == {"cat": 0, "glass table": -1}
