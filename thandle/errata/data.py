r"""The slips of the source notes, read from the package data file ``slips.toml``.

Each ``[[erratum]]`` table of the TOML file becomes one :class:`Erratum`, by
field name (so ``source`` and ``correct`` cannot be swapped unseen); the file's
``[confirmed]`` table lists the claims checked and found right. The file is the
only list of the slips: the chapters and the errata appendix refer to them by
:attr:`Erratum.key`.

Examples
--------
>>> find("2.4.3-noether-charge").kind
'formula'
>>> find("3.5-jdot").origin
'conversion'
>>> summary({e.key: True for e in ERRATA}).endswith("all checks pass")
True
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, fields
from importlib import resources

__all__ = [
    "ERRATA",
    "CONFIRMED",
    "KINDS",
    "ORIGINS",
    "find",
    "summary",
]  # Erratum: a record, see thandle.errata

KINDS = ("formula", "integral", "label", "wording", "reference", "precision")
"""Kinds of slip, in this order a wrong formula; a wrong integrand or limit in an integral; a
quantity given the wrong label or name; a statement whose words change the
meaning; a cross-reference to the wrong equation or figure; a claim that needs
a condition it does not state."""

ORIGINS = ("author", "conversion")
"""Where a slip probably comes from, the author's own slip or an artifact of
converting the source file from PDF (a lost overdot, a misread glyph, lost
limits of integration)."""

DATA_FILE = "slips.toml"
"""Name of the package data file (in :mod:`thandle.errata`) that holds the slips."""


def _text(name: str, value: object) -> str:
    if not isinstance(value, str):
        raise TypeError(f"{name} must be a string, got {value!r} ({type(value).__name__})")
    if not value.strip():
        raise ValueError(f"{name} must be a non-empty string, got {value!r}")
    return value


@dataclass(frozen=True)
class Erratum:
    """One slip in the source notes.

    Parameters
    ----------
    key : str
        Short unique identifier, e.g. ``"2.1.4-subscripts"``.
    where : str
        Section and equation number in the source notes.
    source : str
        What the source has (MyST Markdown).
    correct : str
        The correct form (MyST Markdown).
    check : str
        How the errata appendix proves it.
    kind : str
        One of :data:`KINDS`.
    origin : str, default "author"
        One of :data:`ORIGINS`.
    origin_note : str or None, default None
        For a conversion artifact, what was probably lost or misread (required then).

    Examples
    --------
    >>> Erratum("x", "§1", "a", "b", "sympy", "formula").origin
    'author'
    >>> Erratum("x", "§1", "a", "b", "sympy", "typo")
    Traceback (most recent call last):
    ...
    ValueError: kind must be one of ('formula', 'integral', ..., 'precision'), got 'typo'
    """

    key: str
    where: str
    source: str
    correct: str
    check: str
    kind: str
    origin: str = "author"
    origin_note: str | None = None

    def __post_init__(self) -> None:
        for name in ("key", "where", "source", "correct", "check", "kind", "origin"):
            _text(name, getattr(self, name))
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}, got {self.kind!r}")
        if self.origin not in ORIGINS:
            raise ValueError(f"origin must be one of {ORIGINS}, got {self.origin!r}")
        if self.origin == "conversion":
            _text("origin_note", self.origin_note)
        elif self.origin_note is not None:
            raise ValueError(
                f"origin_note is only for conversion artifacts, got {self.origin_note!r} "
                f"for origin {self.origin!r}"
            )


_FIELDS = tuple(f.name for f in fields(Erratum))
_REQUIRED = _FIELDS[:6]


def _erratum(row: object, index: int) -> Erratum:
    if not isinstance(row, Mapping):
        raise TypeError(f"erratum {index} of {DATA_FILE} must be a table, got {row!r}")
    unknown = sorted(set(row) - set(_FIELDS))
    missing = sorted(set(_REQUIRED) - set(row))
    if unknown or missing:
        raise ValueError(
            f"erratum {index} of {DATA_FILE} ({row.get('key')!r}): "
            f"unknown fields {unknown}, missing fields {missing}"
        )
    return Erratum(**row)


def _parse(document: Mapping) -> tuple[tuple[Erratum, ...], tuple[str, ...]]:
    """The errata and the confirmed claims of a parsed TOML document, checked."""
    errata = tuple(_erratum(row, i) for i, row in enumerate(document.get("erratum", ())))
    keys = [e.key for e in errata]
    duplicates = sorted({k for k in keys if keys.count(k) > 1})
    if duplicates:
        raise ValueError(f"{DATA_FILE} has duplicate keys {duplicates}")
    confirmed = tuple(_text("confirmed claim", c) for c in document.get("confirmed", {}).get("claims", ()))
    return errata, confirmed


def _load() -> tuple[tuple[Erratum, ...], tuple[str, ...]]:
    with resources.files(__package__).joinpath(DATA_FILE).open("rb") as stream:
        return _parse(tomllib.load(stream))


ERRATA, CONFIRMED = _load()
ERRATA: tuple[Erratum, ...]
"""The slips, in the order of the source."""
CONFIRMED: tuple[str, ...]
"""Claims of the source notes checked in the errata appendix and found correct."""

_BY_KEY = {e.key: e for e in ERRATA}


def find(key: str) -> Erratum:
    """The erratum with the given key.

    Examples
    --------
    >>> find("3.6.3-missing-omega").where
    '§3.6, (3.6.3)'
    >>> find("no-such-key")
    Traceback (most recent call last):
    ...
    KeyError: "key must name an erratum in ERRATA, got 'no-such-key'"
    """
    key = _text("key", key)
    try:
        return _BY_KEY[key]
    except KeyError:
        raise KeyError(f"key must name an erratum in ERRATA, got {key!r}") from None


def summary(passed: Mapping[str, bool]) -> str:
    """One line on the checks: how many slips, and whether every check passed.

    Parameters
    ----------
    passed : mapping of str to bool
        For each erratum key, whether its computed check passed.

    Raises
    ------
    ValueError
        If a key of :data:`ERRATA` is missing, or an unknown key is given.

    Examples
    --------
    >>> summary({e.key: True for e in ERRATA})  # doctest: +ELLIPSIS
    '... slips, all checks pass'
    >>> summary({})  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    ValueError: passed is missing checks for ...
    """
    if not isinstance(passed, Mapping):
        raise TypeError(f"passed must be a mapping of erratum keys to bools, got {passed!r}")
    for key, value in passed.items():
        if not isinstance(value, bool):
            raise TypeError(f"passed must map keys to bools, got {key!r}: {value!r}")
    missing = sorted(set(_BY_KEY) - set(passed))
    extra = sorted(set(passed) - set(_BY_KEY))
    if missing:
        raise ValueError(f"passed is missing checks for {missing}")
    if extra:
        raise ValueError(f"passed has unknown keys {extra}")
    failed = [e.key for e in ERRATA if not passed[e.key]]
    if failed:
        return f"{len(ERRATA)} slips, {len(failed)} checks FAIL: {', '.join(failed)}"
    return f"{len(ERRATA)} slips, all checks pass"
