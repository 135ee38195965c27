"""The built parts the personalization loop runs on: controllers C_θ and the interpreter A.

Building them is the slow part (a controller compiles its subproblems, the
interpreter loads the sentence model), so they are built once and shared: one
controller per environment file, one interpreter whose model and classifier
serve every set of obstacle types.  A :class:`Session` holds a ``Parts``; the
study's workers keep one per process.
"""

from __future__ import annotations

from collections import OrderedDict
from typing import TYPE_CHECKING, Mapping, Sequence

if TYPE_CHECKING:
    from .environment import Environment


class Parts:
    """Controllers by environment source and interpreters by obstacle types, built on first use.

    ``interpreter`` is any object with the Interpreter's ``types``,
    ``with_types``, ``load`` and ``extract`` (a stand-in in tests, the oracle
    in studies); without one the real Interpreter is built with ``model``.
    """

    def __init__(self, model: str | None = None, interpreter=None, max_controllers: int | None = None):
        self.model = model
        self._base_interpreter = interpreter
        self.max_controllers = max_controllers              # keep only the most recently used
        self._controllers: OrderedDict[str, object] = OrderedDict()
        self._interpreters: dict[tuple[str, ...], object] = {}

    def controller(self, env: "Environment"):
        """The controller for ``env`` (one per environment file)."""
        if env.source not in self._controllers:
            from .controller import Controller

            self._controllers[env.source] = Controller(env)
        self._controllers.move_to_end(env.source)
        while self.max_controllers is not None and len(self._controllers) > self.max_controllers:
            self._controllers.popitem(last=False)
        return self._controllers[env.source]

    def interpreter(self, types: Sequence[str], aliases: Mapping[str, Sequence[str]] | None = None):
        """The interpreter for these obstacle types (and the user's other words for them,
        ``aliases``), sharing the model and classifier."""
        types, aliases = tuple(types), dict(aliases or {})
        key = (types, tuple(sorted((t, tuple(a)) for t, a in aliases.items())))
        if key not in self._interpreters:
            base = self._base_interpreter
            if base is None:
                from .interpreter import Interpreter

                base = self._base_interpreter = Interpreter(types, model=self.model, aliases=aliases)
            same = tuple(base.types) == types and dict(getattr(base, "aliases", {})) == aliases
            other = base.with_types(types, aliases) if aliases else base.with_types(types)
            self._interpreters[key] = base if same else other
        return self._interpreters[key]
