"""The learned parts of the classifier: the phrase grammar, the token head (numpy against torch),
the shipped weights, and what the examples must never contain (evaluation prompts)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from chatmpc_cli import interpreter as I
from chatmpc_cli.interpreter import classifier as C
from chatmpc_cli.interpreter.examples import _examples_digest
from chatmpc_cli.interpreter.grammar import GrammarError, expand, read_grammar
from chatmpc_cli.interpreter.token_head import _PARAMS, TokenHead, _gru, _member_logits

INTENTS = Path(__file__).resolve().parent / "data" / "intents"
GRAMMAR = I.data_path("prompts") / "intents" / "grammar.txt"


def test_the_grammar_expands_the_same_way_every_time_into_every_class():
    first, second = expand(GRAMMAR), expand(GRAMMAR)
    assert first == second
    labels = [label for _, label in first]
    assert len(first) >= 2500 and {"away", "closer", "none"} == set(labels)
    assert min(labels.count(c) for c in ("away", "closer", "none")) >= 400
    assert all("{obj}" in text and "<" not in text for text, _ in first)


def test_grammar_errors_name_the_file_and_line(tmp_path):
    bad = tmp_path / "g.txt"
    bad.write_text("= a: x | y\naway*3\t<a> the {obj}\nclosr*2\tgo near the {obj}\n")
    with pytest.raises(GrammarError, match=r"g.txt:3: expected"):
        read_grammar(bad)
    bad.write_text("= a: x | <b>\naway*3\t<a> the {obj}\n")
    with pytest.raises(GrammarError, match=r"slot <a> uses unknown slot <b>"):
        read_grammar(bad)


def test_a_template_gives_distinct_clauses_up_to_its_count(tmp_path):
    g = tmp_path / "g.txt"
    g.write_text("= v: keep away from | stay clear of\n= t: | please\naway*3\t<v> the {obj} <t>\n"
                 "closer*50\tgo near the {obj} | hug the {obj}\n")
    out = expand(g)
    assert len([1 for _, label in out if label == "away"]) == 3
    assert sorted(t for t, label in out if label == "closer") == ["Go near the {obj}", "Hug the {obj}"]


@pytest.mark.parametrize("name", ["dev", "dev2", "test"])
def test_no_evaluation_prompt_is_a_grammar_clause(name):
    """Short generic clauses ("keep away from the object", "you needn't give the object so much
    room") coincide by nature; no clause of nine words or more is an evaluation prompt's."""
    norm = lambda t: " ".join(t.lower().replace("\u2019", "'").strip(" .!?").split())  # noqa: E731
    hand = {norm(t) for t, _ in I.load_examples(grammar=False)}
    grammar = {norm(t) for t, _ in I.load_examples()} - hand
    for line in (INTENTS / f"{name}.tsv").read_text(encoding="utf-8").splitlines():
        if line.strip() and not line.startswith("#"):
            _, _, prompt, marker = line.split("\t")
            units, _ = I.split_units(prompt, list(I.parse_marker(marker)))
            for unit in units:
                text = norm(unit.text)
                assert len(text.split()) < 9 or text not in grammar, prompt


def test_the_numpy_gru_is_torchs():
    torch = pytest.importorskip("torch")
    torch.manual_seed(0)
    gru = torch.nn.GRU(7, 5, batch_first=True, bidirectional=True)
    X = np.random.default_rng(0).normal(size=(6, 7)).astype(np.float32)
    with torch.no_grad():
        want = gru(torch.from_numpy(X)[None])[0][0].numpy()
    t = {n: v.detach().numpy() for n, v in gru.named_parameters()}
    fwd = _gru(X, t["weight_ih_l0"], t["weight_hh_l0"], t["bias_ih_l0"], t["bias_hh_l0"])
    bwd = _gru(X[::-1], t["weight_ih_l0_reverse"], t["weight_hh_l0_reverse"], t["bias_ih_l0_reverse"],
               t["bias_hh_l0_reverse"])[::-1]
    np.testing.assert_allclose(np.hstack([fwd, bwd]), want, atol=1e-5)


def _random_member(rng, D=6, H=4):
    shapes = {"ih_f": (3 * H, D), "hh_f": (3 * H, H), "bih_f": (3 * H,), "bhh_f": (3 * H,),
              "ih_b": (3 * H, D), "hh_b": (3 * H, H), "bih_b": (3 * H,), "bhh_b": (3 * H,),
              "att_w": (2 * H,), "att_b": (), "w1": (5, 2 * H + D), "b1": (5,), "w2": (3, 5), "b2": (3,)}
    return {k: rng.normal(size=shapes[k]).astype(np.float32) for k in _PARAMS}


def test_a_token_head_survives_saving_and_averages_its_networks(tmp_path):
    rng = np.random.default_rng(1)
    members = [_random_member(rng), _random_member(rng)]
    head = TokenHead(members, "model-x", "digest-y", (np.ones((3, 4)), np.zeros(3)))
    tokens = [rng.normal(size=(n, 6)).astype(np.float32) for n in (1, 4, 9)]
    P = head.proba(tokens)
    assert P.shape == (3, 3) and np.allclose(P.sum(axis=1), 1)
    one = [np.exp(z - z.max()) / np.exp(z - z.max()).sum() for z in (_member_logits(m, tokens[1]) for m in members)]
    np.testing.assert_allclose(P[1], (one[0] + one[1]) / 2, rtol=1e-5)
    head.save(tmp_path / "h.npz")
    back = TokenHead.load(tmp_path / "h.npz")
    assert (back.fingerprint, back.digest, len(back.members)) == ("model-x", "digest-y", 2)
    np.testing.assert_allclose(back.proba(tokens), P, atol=2e-3)       # stored as float16
    np.testing.assert_array_equal(back.sentence_head[0], np.ones((3, 4)))
    with pytest.raises((OSError, ValueError, KeyError)):
        TokenHead.load(tmp_path / "missing.npz")


@pytest.mark.slow
def test_the_shipped_head_is_trained_for_the_shipped_examples_and_the_default_model(tmp_path, monkeypatch):
    """As on a fresh machine: the examples cut by this code, nothing cached."""
    monkeypatch.setenv("CHATMPC_CACHE_DIR", str(tmp_path))
    head = TokenHead.load(C.shipped_head_path())
    embedder = I.load_embedder()
    assert head.fingerprint == embedder.fingerprint
    assert head.digest == _examples_digest(I.load_examples()), \
        "the examples changed: run python scripts/train_token_head.py"
    assert head.sentence_head is not None and len(head.members) >= 1
    it = I.Interpreter(("vase", "toy")).load()
    assert it._classifier.token_head is not None


def test_an_embedder_without_token_embeddings_gets_no_token_head():
    class Plain:
        name, identity = "plain", "plain-v1"

        def encode(self, sentences):
            return np.ones((len(sentences), 3), np.float32)

    assert C._shipped_head(Plain()) is None


def test_the_cached_grammar_expansion_is_keyed_by_the_code_that_cuts_it(tmp_path, monkeypatch):
    """A change to the clause splitter changes the examples ("top-heavy" is one word since the
    hyphen stopped cutting clauses): an expansion cached by older code must not be used."""
    from chatmpc_cli.interpreter import examples as X

    monkeypatch.setenv("CHATMPC_CACHE_DIR", str(tmp_path))
    fresh = X._grammar_examples(GRAMMAR)
    (cached,) = tmp_path.glob("grammar-*.json")
    cached.write_text('[["the object is bogus", "none"]]', encoding="utf-8")
    assert X._grammar_examples(GRAMMAR) == [("the object is bogus", "none")]      # the cache is used
    monkeypatch.setattr(X, "_cutting_code_digest", lambda: b"other cutting code")
    assert X._grammar_examples(GRAMMAR) == fresh                                  # but not by other code

