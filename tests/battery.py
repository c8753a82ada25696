"""The bad-input battery: call a public function with bad values, one argument at a time.

A :class:`Spec` says how to call one public callable with valid arguments and what kind
of value each argument takes; :func:`check_spec` then replaces each argument in turn by
every bad value of its kind and collects the calls that did not raise a ValueError or
TypeError naming that argument.
"""

from __future__ import annotations

import importlib
import inspect
import pkgutil
from dataclasses import dataclass, field
from typing import Any, Callable

NAN, INF = float("nan"), float("inf")

#: Bad values by the kind of argument. Every kind refuses None, text and booleans.
BAD = {
    "real": [None, "1.0", True, NAN, INF, -INF, [1.0, 2.0]],
    "positive": [None, "1.0", True, NAN, INF, -INF, -1.0, 0.0, [1.0, 2.0]],
    "nonnegative": [None, "1.0", True, NAN, INF, -1.0],
    "count": [None, "3", True, 2.5, NAN, -1, 0],
    "axis": [None, "1", True, 0, 4, 1.5],
    "vector3": [None, "xyz", True, [NAN, 0.0, 1.0], [INF, 0.0, 1.0], [1.0, 2.0], [[1.0, 2.0, 3.0]]],
    "nonzero_vector3": [None, "xyz", True, [NAN, 0.0, 1.0], [1.0, 2.0], [0.0, 0.0, 0.0]],
    "moments": [None, "abc", True, [NAN, 1.0, 1.0], [1.0, 2.0], [-1.0, 2.0, 2.0], [0.0, 1.0, 1.0], [1.0, 1.0, 3.0]],
    "times": [None, "t", True, [0.0, NAN], [0.0, INF], [[0.0, 1.0], [2.0, 3.0]]],
    "positive_array": [None, "a", True, [NAN], [INF], [-1.0], [0.0]],
}


@dataclass
class Spec:
    """How to call one public callable: valid keyword arguments and each one's kind."""

    call: Callable[..., Any]
    valid: dict[str, Any]
    kinds: dict[str, str]
    extra_bad: dict[str, list] = field(default_factory=dict)

    def bad_values(self, name: str) -> list:
        return BAD[self.kinds[name]] + self.extra_bad.get(name, [])


def check_spec(spec: Spec) -> list[str]:
    """Every (argument, bad value) whose call did not fail cleanly, as messages."""
    failures = []
    spec.call(**spec.valid)  # the valid call itself must work
    for name in spec.kinds:
        for bad in spec.bad_values(name):
            arguments = dict(spec.valid, **{name: bad})
            try:
                spec.call(**arguments)
            except (ValueError, TypeError) as error:
                if name not in str(error):
                    failures.append(f"{name}={bad!r}: {type(error).__name__} does not name {name!r}: {error}")
            except Exception as error:  # noqa: BLE001 - any other exception is a failure to validate
                failures.append(f"{name}={bad!r}: raised {type(error).__name__} instead: {error}")
            else:
                failures.append(f"{name}={bad!r}: accepted")
    return failures


def unchecked_parameters(spec: Spec, function: Callable) -> list[str]:
    """Parameters of ``function`` that the spec gives no kind for (so are never tested)."""
    signature = inspect.signature(function)
    names = [
        p.name
        for p in signature.parameters.values()
        if p.name not in ("self", "cls") and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)
    ]
    return [n for n in names if n not in spec.kinds and n not in spec.valid]


def public_callables(package: str = "thandle") -> dict[str, Callable]:
    """Every function and class named in the ``__all__`` of the package and its modules,
    keyed by the module that defines it (re-exports count once)."""
    root = importlib.import_module(package)
    modules = [root] + [
        importlib.import_module(info.name)
        for info in pkgutil.walk_packages(root.__path__, prefix=package + ".")
        if not info.name.rsplit(".", 1)[-1].startswith("_")
    ]
    found = {}
    for module in modules:
        for name in getattr(module, "__all__", []):
            obj = getattr(module, name)
            if inspect.isfunction(obj) or inspect.isclass(obj):
                found[f"{obj.__module__}.{obj.__qualname__}"] = obj
    return found
