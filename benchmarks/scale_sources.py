"""The controller class of a benchmark's variant: this package's, or another checkout's."""

from __future__ import annotations

import sys
from pathlib import Path

_SOURCES: dict[str, type] = {}


def controller_class(kwargs: dict):
    """(the Controller class, its keyword arguments): this package's, or with ``source`` the one
    of the chatmpc_cli package in that directory, loaded under a name of its own."""
    kwargs = dict(kwargs)
    source = kwargs.pop("source", None)
    if source is None:
        from chatmpc_cli.controller import Controller

        return Controller, kwargs
    if source not in _SOURCES:
        import importlib
        import importlib.util

        package = Path(source) / "chatmpc_cli"
        name = f"_chatmpc_cli_{len(_SOURCES)}"
        spec = importlib.util.spec_from_file_location(name, package / "__init__.py",
                                                      submodule_search_locations=[str(package)])
        if spec is None:
            raise FileNotFoundError(f"no chatmpc_cli package in {source}")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
        _SOURCES[source] = importlib.import_module(f"{name}.controller").Controller
    return _SOURCES[source], kwargs
