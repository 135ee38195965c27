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

from ..resources import data_path
from .classifier import _CLASSIFIERS, IntentClassifier, _example_embeddings, features, polarity_votes
from .clauses import Unit, split_units
from .embedding import Embedder, ModelError, default_model_path, load_embedder
from .examples import CLASSES, MARKER_OF_CLASS, example_words, load_examples, parse_marker
from .extractor import Interpreter
from .mentions import Mention, find_mentions
from .nouns import ASK_SIMILARITY, MAP_SIMILARITY, NounMatcher
from .polarity import Polarity, polarity
from .reading import CONFIDENCE_THRESHOLD, MARGIN_THRESHOLD, Clause, Intent, Interpretation, Reading
from .text import MAX_PROMPT_CHARS, PLACEHOLDER, PromptError, check_prompt, correct_spelling, strip_negation
from .updater import (
    DEFAULT_UPDATER, MODES, UPDATER_NAMES, AdaptiveStep, Update, Updater, get_updater, update_theta,
)

__all__ = [
    "ASK_SIMILARITY", "CLASSES", "CONFIDENCE_THRESHOLD", "MAP_SIMILARITY", "MARGIN_THRESHOLD", "MARKER_OF_CLASS",
    "MAX_PROMPT_CHARS", "MODES", "PLACEHOLDER", "Clause", "Embedder", "Intent", "IntentClassifier",
    "Interpretation", "Interpreter", "Mention", "ModelError", "NounMatcher", "Polarity", "PromptError", "Reading",
    "Unit", "check_prompt", "correct_spelling", "data_path", "default_model_path", "example_words", "features",
    "find_mentions", "load_embedder", "load_examples", "parse_marker", "polarity", "polarity_votes",
    "split_units", "strip_negation", "update_theta", "_CLASSIFIERS", "_example_embeddings",
    "AdaptiveStep", "DEFAULT_UPDATER", "UPDATER_NAMES", "Update", "Updater", "get_updater",
]
