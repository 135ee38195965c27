"""The interpreter A of ChatMPC: intent extractor f_int and parameter updater f_up.

A prompt p becomes an update marker s in {-1, 0, +1}^q, one entry per obstacle
type, and the parameter theta (one barrier rate gamma per type) is updated as
theta <- pow(d, s) * theta (the paper's rule) or theta + d * s.

    -1  keep further away / be more careful with that type (gamma shrinks)
    +1  may come closer / be less careful (gamma grows)
     0  not addressed

How f_int works:

1. Find where the prompt names an obstacle type of the environment (string
   matching that tolerates plurals and small typos, see :func:`find_mentions`).
2. Cut the prompt into clauses ("but", "and", ";", ",", ...) and give every
   clause the types it talks about; a clause without a type ("it breaks
   easily") belongs to its neighbour (:func:`split_units`).
3. Replace each type name by a neutral placeholder and classify each clause
   as *away*, *closer* or *none* with three experts multiplied: a small
   network over the sentence model's token embeddings (the token head,
   trained offline), a logistic regression on the clause's sentence embedding
   with its negation words taken out, and the polarity layer's reading of its
   distance, care and contact words (:class:`IntentClassifier`).  Both heads
   learn from the example sentences in ``prompts/intents/`` (hand-written
   clauses and the phrase grammar) and the paper's Table I.
4. A reading that is not confident carries a question to ask before it is
   applied; a prompt that names no known type gives 0 and a note.

The modules, in the order a prompt meets them:

    text.py         checks, words, negation
    mentions.py     where the prompt names a type
    clauses.py      one clause per type it is about
    embedding.py    the sentence model (offline), caches
    examples.py     the example sentences the classifier learns from
    grammar.py      the phrase grammar that writes most of them
    token_head.py   the network over token embeddings (numpy; trained by scripts/train_token_head.py)
    classifier.py   embeddings -> away / closer / none
    extractor.py    f_int, and the Interpreter A = f_up o f_int
    updater.py      f_up

The heavy imports (torch, sentence_transformers) happen only when a model is
loaded, never at import time of this package.
"""

from __future__ import annotations

import importlib

# polarity is both a module and its function: bound here, the function wins
# whenever the module is imported (the module is light: regular expressions).
from .polarity import Polarity, polarity  # noqa: F401  (public names, listed in _WHERE)

# Each public name and the module it lives in.  They are imported on first use
# (PEP 562), so that ``from .interpreter.updater import ...`` or a chat's start,
# which needs f_up long before f_int, does not load the classifier.
_WHERE = {
    "data_path": "..resources",
    **dict.fromkeys(("_CLASSIFIERS", "IntentClassifier", "_example_embeddings", "features", "polarity_votes"),
                    ".classifier"),
    **dict.fromkeys(("Unit", "split_units"), ".clauses"),
    **dict.fromkeys(("Embedder", "ModelError", "default_model_path", "load_embedder"), ".embedding"),
    **dict.fromkeys(("CLASSES", "MARKER_OF_CLASS", "example_words", "load_examples", "parse_marker"), ".examples"),
    "Interpreter": ".extractor",
    **dict.fromkeys(("Mention", "find_mentions"), ".mentions"),
    **dict.fromkeys(("ASK_SIMILARITY", "MAP_SIMILARITY", "NounMatcher"), ".nouns"),
    **dict.fromkeys(("Polarity", "polarity"), ".polarity"),      # bound above
    **dict.fromkeys(("CONFIDENCE_THRESHOLD", "MARGIN_THRESHOLD", "Clause", "Intent", "Interpretation", "Reading"),
                    ".reading"),
    **dict.fromkeys(("MAX_PROMPT_CHARS", "PLACEHOLDER", "PromptError", "check_prompt", "correct_spelling",
                     "strip_negation"), ".text"),
    **dict.fromkeys(("DEFAULT_UPDATER", "MODES", "UPDATER_NAMES", "AdaptiveStep", "Feedback", "Update", "Updater",
                     "get_updater", "update_theta"), ".updater"),
}

__all__ = list(_WHERE)


def __getattr__(name: str):
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(_WHERE[name], __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(_WHERE))
