"""The one translator from a pydantic ``ValidationError`` to koopsumo's one-line error:
``<key>: <value> is not allowed; allowed: <what>`` (the key dotted from the top of the
file, e.g. ``head.depth``), ``<key>: unknown key; allowed: <keys>``, ``<key>: required
key is missing``. Used for scenarios, sweeps, training and generator configs and
controller settings alike.
"""

from __future__ import annotations

import re
import typing
from collections.abc import Mapping, Sequence
from typing import Any

from pydantic import BaseModel, ValidationError

#: pydantic's names of union members in an error location (not keys of the file)
_MEMBER_TAG = re.compile(r"^(float|int|str|bool|none|literal\[.*\]|function-.*|constrained-.*|list\[.*\]|dict\[.*\])$")

_TYPE_WORDS = {
    "int_type": "an integer",
    "int_parsing": "an integer",
    "int_from_float": "an integer",
    "float_type": "a finite number",
    "float_parsing": "a finite number",
    "finite_number": "a finite number",
    "bool_type": "true, false",
    "bool_parsing": "true, false",
    "string_type": "a string",
    "dict_type": "a mapping of keys",
    "model_type": "a mapping of keys",
    "model_attributes_type": "a mapping of keys",
    "list_type": "a list",
}
_BOUND_WORDS = {
    "greater_than": ("gt", ">"),
    "greater_than_equal": ("ge", ">="),
    "less_than": ("lt", "<"),
    "less_than_equal": ("le", "<="),
}


def allowed_words(errors: Sequence[Mapping[str, Any]]) -> str:
    """'what is allowed' from the pydantic errors of one field."""
    words: list[str] = []
    for err in errors:
        kind, ctx = err.get("type", ""), err.get("ctx") or {}
        if kind == "literal_error":
            w = str(ctx.get("expected", "")).replace("'", "").replace(" or ", ", ")
        elif kind in _BOUND_WORDS:
            key, sym = _BOUND_WORDS[kind]
            w = f"{sym} {ctx.get(key)}"
        else:
            msg = str(err.get("msg", "a valid value")).removeprefix("Value error, ")
            w = _TYPE_WORDS.get(kind, msg[:1].lower() + msg[1:])
        if w not in words:
            words.append(w)
    return " or ".join(words)


def _loc(err: Mapping[str, Any], tags: Mapping[str, Any] | None = None) -> tuple:
    return tuple(
        p for p in err.get("loc", ()) if isinstance(p, int) or not (_MEMBER_TAG.match(str(p)) or p in (tags or {}))
    )


def _model_at(root: Any, loc: tuple, tags: Mapping[str, Any]) -> Any:
    """The sub-model that holds the last key of ``loc`` (for 'unknown key' messages)."""
    cur: Any = root
    for part in loc[:-1]:
        if isinstance(part, int) or cur is None:
            continue
        fields = getattr(cur, "model_fields", {})
        cur = _first_model(fields[part].annotation) if part in fields else tags.get(part)
    return cur


def _first_model(ann: Any) -> Any:
    if isinstance(ann, type) and issubclass(ann, BaseModel):
        return ann
    for arg in typing.get_args(ann):
        m = _first_model(arg)
        if m is not None:
            return m
    return None


def _shown(val: Any) -> str:
    text = repr(val)
    return text if len(text) < 80 else text[:60] + "..."


def validation_message(
    exc: ValidationError,
    root: type[BaseModel] | None = None,
    prefix: str = "",
    tags: Mapping[str, Any] | None = None,
    hidden: tuple[str, ...] = ("base_dir",),
) -> str:
    """One line for the first error of ``exc``. ``root``: the validated model (its
    sub-models name the allowed keys); ``prefix``: dotted key of the model in its file;
    ``tags``: union tag -> member model (a ``type: brake`` block)."""
    errs = exc.errors()
    err = errs[0]
    loc = _loc(err, tags)
    key = ".".join(str(p) for p in ((prefix,) if prefix else ()) + loc) or prefix or "top level"
    val = err.get("input")
    kind = err["type"]
    if kind == "extra_forbidden":
        model = _model_at(root, _loc(err), tags or {})
        allowed = sorted(k for k in getattr(model, "model_fields", {}) if k not in hidden)
        return f"{key}: unknown key; allowed: {', '.join(allowed) or '(none)'}"
    if kind == "finite_number":
        return f"{key}: {_shown(val)} must be a finite number"
    if kind == "missing":
        return f"{key}: required key is missing"
    if kind == "union_tag_invalid":
        expected = str((err.get("ctx") or {}).get("expected_tags", "")).replace("'", "")
        tag = val.get("type") if isinstance(val, dict) else val
        return f"{key}: unknown type {tag!r}; allowed: {expected}"
    same = [e for e in errs if _loc(e, tags) == loc]
    return f"{key}: {_shown(val)} is not allowed; allowed: {allowed_words(same)}"
