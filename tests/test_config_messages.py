"""The one dotted-override parser and the one validation-error translator, unit by unit."""

from __future__ import annotations

from typing import Literal

import pytest
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from koopsumo.config.dotted import apply_all, apply_mapping, parse_assignment, parse_key, set_path
from koopsumo.config.messages import allowed_words, validation_message
from koopsumo.errors import ConfigError


class Inner(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    x: float = Field(1.0, gt=0, le=5)
    kind: Literal["a", "b"] = "a"


class Outer(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)
    inner: Inner = Field(default_factory=Inner)
    n: int = 3
    name: str
    items: list[Inner] = Field(default_factory=list)


def msg(data: dict, prefix: str = "") -> str:
    with pytest.raises(ValidationError) as exc:
        Outer.model_validate(data)
    return validation_message(exc.value, Outer, prefix=prefix)


def test_messages_name_key_value_and_what_is_allowed():
    assert msg({"name": "a", "inner": {"x": 0}}) == "inner.x: 0 is not allowed; allowed: > 0.0"
    assert msg({"name": "a", "inner": {"x": 7}}) == "inner.x: 7 is not allowed; allowed: <= 5.0"
    assert msg({"name": "a", "inner": {"x": float("nan")}}) == "inner.x: nan must be a finite number"
    assert msg({"name": "a", "inner": {"kind": "c"}}) == "inner.kind: 'c' is not allowed; allowed: a, b"
    assert msg({"name": "a", "n": "many"}) == "n: 'many' is not allowed; allowed: an integer"
    assert msg({"name": "a", "inner": {"y": 1}}) == "inner.y: unknown key; allowed: kind, x"
    assert msg({"name": "a", "zz": 1}) == "zz: unknown key; allowed: inner, items, n, name"
    assert msg({"name": "a", "items": [{"x": 1}, {"q": 2}]}) == "items.1.q: unknown key; allowed: kind, x"
    assert msg({}) == "name: required key is missing"
    assert msg({}, prefix="sweep") == "sweep.name: required key is missing"
    long = "y" * 200
    assert msg({"name": "a", "n": long}).startswith(f"n: '{'y' * 59}...")
    assert msg({"name": "a", "inner": 3}) == "inner: 3 is not allowed; allowed: a mapping of keys"


def test_allowed_words_joins_distinct_words():
    errs = [
        {"type": "greater_than", "ctx": {"gt": 0}},
        {"type": "greater_than", "ctx": {"gt": 0}},
        {"type": "less_than_equal", "ctx": {"le": 1}},
        {"type": "value_error", "msg": "Value error, Odd"},
    ]
    assert allowed_words(errs) == "> 0 or <= 1 or odd"
    assert (
        allowed_words([{"type": "less_than", "ctx": {"lt": 2}}, {"type": "greater_than_equal", "ctx": {"ge": 1}}])
        == "< 2 or >= 1"
    )
    assert allowed_words([{"type": "bool_type"}]) == "true, false"


@pytest.mark.parametrize(
    "key,parts",
    [
        ("a", ["a"]),
        ("a.b_2.c", ["a", "b_2", "c"]),
        (" a.b ", ["a", "b"]),
        ("order.0.role", ["order", "0", "role"]),
        ("x-y", ["x-y"]),
    ],
)
def test_parse_key(key, parts):
    assert parse_key(key) == parts


@pytest.mark.parametrize(
    "key,needle",
    [
        ("", "empty key"),
        ("a..b", "an empty part"),
        (".a", "an empty part"),
        ("a.", "an empty part"),
        ("a b", "the part 'a b'"),
        ("2x", "the part '2x'"),
        (None, "empty key"),
        ("a.-b", "the part '-b'"),
    ],
)
def test_parse_key_refuses(key, needle):
    with pytest.raises(ConfigError, match=needle):
        parse_key(key, "--set")


def test_parse_assignment_values_are_yaml():
    assert parse_assignment("a=3") == (["a"], 3)
    assert parse_assignment("a={type: b, d: 2}") == (["a"], {"type": "b", "d": 2})
    assert parse_assignment("a=x=y") == (["a"], "x=y")
    assert parse_assignment("a=  ") == (["a"], "")
    assert parse_assignment("a=: bad: [") == (["a"], ": bad: [")  # not YAML: the raw text
    with pytest.raises(ConfigError, match=r"--set 'a': expected key=value, e.g. --set duration=60"):
        parse_assignment("a")


DEFAULTS = {"head": {"type": "sin", "amp": 5}, "vt": {"car": {"a": 1, "T": 1.1}}, "lst": [{"r": "h"}]}


def test_set_path_takes_missing_blocks_from_the_defaults():
    d: dict = {}
    set_path(d, ["vt", "car", "T"], 1.5, defaults=DEFAULTS)
    assert d == {"vt": {"car": {"a": 1, "T": 1.5}}}
    assert DEFAULTS["vt"]["car"]["T"] == 1.1  # the defaults are copied, never changed
    d = {}
    set_path(d, ["new", "k"], 1, defaults=DEFAULTS)
    assert d == {"new": {"k": 1}}
    d = {"head": None}
    set_path(d, ["head", "amp"], 2, defaults=None)
    assert d == {"head": {"amp": 2}}


def test_type_switch_resets_the_block_against_the_default_type():
    d = {"head": {"amp": 3}}  # type not written: the default's, sin
    set_path(d, ["head", "type"], "sin", defaults=DEFAULTS)
    assert d == {"head": {"amp": 3, "type": "sin"}}
    d = {"head": {"amp": 3}}
    set_path(d, ["head", "type"], "brake", defaults=DEFAULTS)
    assert d == {"head": {"type": "brake"}}
    d = {"type": "x", "k": 1}
    set_path(d, ["type"], "y")  # at the top level too
    assert d == {"type": "y"}


def test_apply_all_puts_type_keys_first_and_copies_values():
    v = {"deep": [1]}
    d = apply_all(
        {"head": {"type": "sin", "amp": 1}}, [(["head", "depth"], 7), (["head", "type"], "brake"), (["head", "v"], v)]
    )
    assert d == {"head": {"type": "brake", "depth": 7, "v": {"deep": [1]}}}
    v["deep"].append(2)
    assert d["head"]["v"] == {"deep": [1]}
    assert apply_mapping({}, {"a.b": 1, "c": 2}, "sweep key") == {"a": {"b": 1}, "c": 2}
    with pytest.raises(ConfigError, match=r"sweep key 'a\.\.b'"):
        apply_mapping({}, {"a..b": 1}, "sweep key")


def test_lists_by_index():
    d = {"lst": [{"r": "h"}, {"r": "h"}]}
    set_path(d, ["lst", "1", "r"], "c")
    assert d == {"lst": [{"r": "h"}, {"r": "c"}]}
    set_path(d, ["lst", "0"], {"r": "x"})
    assert d["lst"][0] == {"r": "x"}
    for parts, needle in (
        (["lst", "2", "r"], r"lst has 2 items; allowed: an index 0\.\.1"),
        (["lst", "5"], r"index out of range; allowed: 0\.\.1"),
        (["lst", "r", "x"], "an index"),
    ):
        with pytest.raises(ConfigError, match=needle):
            set_path(d, parts, 1)
    d = {"lst": [3]}
    set_path(d, ["lst", "0", "k"], 1)
    assert d == {"lst": [{"k": 1}]}


def test_a_value_on_the_way_is_not_silently_replaced():
    with pytest.raises(ConfigError, match=r"--set 'x\.y': x is 1, not a mapping"):
        set_path({"x": 1}, ["x", "y"], 2)
    with pytest.raises(ConfigError, match=r"a\.b is 'text', not a mapping"):
        set_path({"a": {"b": "text"}}, ["a", "b", "c"], 2)


def refused(fn, *args) -> str:
    with pytest.raises(ConfigError) as exc:
        fn(*args)
    return str(exc.value)


def test_parser_messages_word_for_word():
    allowed = "allowed: names (letters, digits, '_') joined by single dots, e.g. head.type or vehicles.order.0.role"
    assert refused(parse_key, "a..b", "--set") == f"--set 'a..b': an empty part is not a key; {allowed}"
    assert refused(parse_key, "a.b c", "sweep key") == f"sweep key 'a.b c': the part 'b c' is not a key; {allowed}"
    assert refused(parse_key, "", "--set") == "--set '': empty key; allowed: a dotted key, e.g. head.type"
    assert refused(parse_assignment, "=3") == "--set '': empty key; allowed: a dotted key, e.g. head.type"
    assert refused(set_path, {"l": [1]}, ["l", "3", "k"], 1) == ("--set 'l.3.k': l has 1 items; allowed: an index 0..0")
    assert refused(set_path, {"l": [1, 2]}, ["l", "x"], 1) == "--set 'l.x': index out of range; allowed: 0..1"
    assert refused(set_path, {"a": {"b": 2}}, ["a", "b", "c"], 1, "sweep key") == (
        "sweep key 'a.b.c': a.b is 2, not a mapping; allowed: keys that lead through mappings"
    )


def test_defaults_are_found_through_lists_and_only_there():
    d: dict = {}
    set_path(d, ["lst", "0", "r"], "c", defaults=DEFAULTS)  # the default list, its first item changed
    assert d == {"lst": [{"r": "c"}]} and DEFAULTS["lst"] == [{"r": "h"}]
    d = {}
    set_path(d, ["vt", "truck", "a"], 2, defaults=DEFAULTS)  # no default truck: a new block
    assert d == {"vt": {"car": {"a": 1, "T": 1.1}, "truck": {"a": 2}}}
    with pytest.raises(ConfigError, match=r"head\.amp is 5, not a mapping"):
        set_path({}, ["head", "amp", "x"], 1, defaults={"head": {"type": "sin", "amp": 5}})
    d = {}
    set_path(d, ["x", "y"], 1, defaults={"x": 3})  # a default that is no mapping: a new one
    assert d == {"x": {"y": 1}}


def test_type_keys_go_first_only_when_the_last_part_is_type():
    d = apply_all({}, [(["a", "kind"], 1), (["a", "type"], "t"), (["type_of"], 2), (["b", "c"], 3)])
    assert d == {"a": {"type": "t", "kind": 1}, "type_of": 2, "b": {"c": 3}}
    assert list(d) == ["a", "type_of", "b"]  # the others keep their order
    d = apply_mapping({"h": {"type": "s", "x": 1}}, {"h.x": 2, "h.type": "s"}, "k")
    assert d == {"h": {"type": "s", "x": 2}}  # the same type: nothing reset
    d = apply_mapping({}, {"h.type": "b"}, "k", {"h": {"type": "s", "amp": 5}})
    assert d == {"h": {"type": "b"}}  # the default block, reset by the new type


def test_translator_word_for_word():
    with pytest.raises(ValidationError) as exc:
        Outer.model_validate({"name": "a", "inner": {"x": 9, "kind": "q"}})
    assert validation_message(exc.value, Outer) == "inner.x: 9 is not allowed; allowed: <= 5.0"
    with pytest.raises(ValidationError) as exc:
        Outer.model_validate({"name": "a", "extra": 1})
    assert validation_message(exc.value, None) == "extra: unknown key; allowed: (none)"
    assert validation_message(exc.value, Outer, hidden=("inner", "items")) == "extra: unknown key; allowed: n, name"
    with pytest.raises(ValidationError) as exc:
        Outer.model_validate({"name": "a", "n": "y" * 100})
    assert validation_message(exc.value, Outer) == f"n: '{'y' * 59}... is not allowed; allowed: an integer"
    with pytest.raises(ValidationError) as exc:
        Outer.model_validate({"name": "a", "n": "y" * 77})  # repr 79 characters: shown whole
    assert validation_message(exc.value, Outer) == f"n: '{'y' * 77}' is not allowed; allowed: an integer"
    with pytest.raises(ValidationError) as exc:
        Outer.model_validate({"name": "a", "n": "y" * 78})  # repr 80 characters: cut
    assert validation_message(exc.value, Outer).startswith(f"n: '{'y' * 59}... is")
    with pytest.raises(ValidationError) as exc:
        Outer.model_validate([1])
    assert validation_message(exc.value, Outer, prefix="cfg") == "cfg: [1] is not allowed; allowed: a mapping of keys"
    assert validation_message(exc.value, Outer).startswith("top level: [1] is not allowed")


class Tagged(BaseModel):
    model_config = ConfigDict(extra="forbid")
    head: Inner | Outer | int | None = None
    u: float | Literal["auto"] = 1.0


def test_union_member_names_are_not_keys():
    with pytest.raises(ValidationError) as exc:
        Tagged.model_validate({"u": "x"})
    assert validation_message(exc.value, Tagged) == "u: 'x' is not allowed; allowed: a finite number or auto"
    with pytest.raises(ValidationError) as exc:
        Tagged.model_validate({"head": {"x": 1, "zz": 2}})
    # pydantic's location is ('head', 'Inner', 'zz'): the member's name is dropped, its keys listed
    m = validation_message(exc.value, Tagged, tags={"Inner": Inner, "Outer": Outer})
    assert m == "head.zz: unknown key; allowed: kind, x"


def test_defaults_of_the_where_and_the_defaults_are_passed_on():
    assert refused(parse_key, "a..b").startswith("--set 'a..b': an empty part")
    assert refused(apply_all, {"x": 1}, [(["x", "y"], 2)]).startswith("--set 'x.y': x is 1")
    assert refused(apply_mapping, {"x": 1}, {"x.y": 2}, "sweep key").startswith("sweep key 'x.y': x is 1")
    assert refused(apply_all, {"x": 1}, [(["x", "y"], 2)], "sweep key").startswith("sweep key 'x.y'")
    assert refused(parse_assignment, "a..b=1", "cases").startswith("cases 'a..b': an empty part")
    assert apply_all({}, [(["vt", "car", "T"], 2)], "--set", DEFAULTS) == {"vt": {"car": {"a": 1, "T": 2}}}
    assert apply_mapping({}, {"vt.car.T": 2}, "k", DEFAULTS) == {"vt": {"car": {"a": 1, "T": 2}}}


def test_list_ends_and_copies():
    with pytest.raises(ConfigError, match=r"index out of range; allowed: 0\.\.1"):
        set_path({"l": [1, 2]}, ["l", "2"], 9)  # one past the end
    v = {"deep": [1]}
    d = {"l": [0]}
    set_path(d, ["l", "0"], v)
    v["deep"].append(2)
    assert d == {"l": [{"deep": [1]}]}  # a copy, not the caller's object
    d = {"lst": {}}  # a mapping where the default has a list: the default's index is not reached
    set_path(d, ["lst", "1", "r"], "c", defaults=DEFAULTS)
    assert d == {"lst": {"1": {"r": "c"}}}


def test_type_switch_looks_up_the_default_of_its_own_block():
    defaults = {"a": {"type": "zz", "h": {"type": "s"}}, "type": "b"}
    d = {"a": {"h": {"amp": 1}}}
    set_path(d, ["a", "h", "type"], "s", defaults=defaults)  # the default of a.h is s: no reset
    assert d == {"a": {"h": {"amp": 1, "type": "s"}}}
    d = {"k": 1}
    set_path(d, ["type"], "b", defaults=defaults)  # the top level has no block default: reset
    assert d == {"type": "b"}


class Brake(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["brake"]
    depth: float = 1.0


class Sine(BaseModel):
    model_config = ConfigDict(extra="forbid")
    type: Literal["sine"]


class Holder(BaseModel):
    model_config = ConfigDict(extra="forbid")
    head: Brake | Sine = Field(discriminator="type")


def test_discriminated_union_tag_and_its_keys():
    with pytest.raises(ValidationError) as exc:
        Holder.model_validate({"head": {"type": "nope"}})
    assert validation_message(exc.value, Holder) == "head: unknown type 'nope'; allowed: brake, sine"
    with pytest.raises(ValidationError) as exc:
        Holder.model_validate({"head": {"type": "brake", "depth": "deep"}})
    tags = {"brake": Brake, "sine": Sine}
    assert (
        validation_message(exc.value, Holder, tags=tags)
        == "head.depth: 'deep' is not allowed; allowed: a finite number"
    )
    with pytest.raises(ValidationError) as exc:
        Holder.model_validate({"head": {"type": "brake", "zz": 1}})
    assert validation_message(exc.value, Holder, tags=tags) == "head.zz: unknown key; allowed: depth, type"


def test_unknown_key_below_a_list_item_names_that_items_keys():
    from koopsumo.config import scenario_from_dict

    with pytest.raises(ConfigError) as exc:
        scenario_from_dict({"vehicles": {"order": [{"idm": {"zz": 1}}]}})
    assert str(exc.value) == "vehicles.order.0.idm.zz: unknown key; allowed: T, a, b, delta, length, s0, v0"


def test_default_found_through_a_list_where_the_file_has_a_mapping():
    d = {"lst": {}}
    set_path(d, ["lst", "0", "x"], 1, defaults=DEFAULTS)  # the default's item 0, x added
    assert d == {"lst": {"0": {"r": "h", "x": 1}}}
    assert refused(set_path, {"a": {"l": [1]}}, ["a", "l", "3", "k"], 1) == (
        "--set 'a.l.3.k': a.l has 1 items; allowed: an index 0..0"
    )
