"""Loading a scenario (koopsumo/config/loading.py, vtypes.py) word for word and at its
boundaries: the messages of every file error, duplicate keys with their lines, the YAML
size limit, ``initial_speed: auto``, the road-length margin worked out by hand, the sumo
section's file checks, and which annotations take a YAML true/false."""

from __future__ import annotations

import typing
from pathlib import Path
from typing import Any, Literal

import pytest

from koopsumo.config import load_scenario, scenario_from_dict
from koopsumo.config.loading import MAX_YAML_BYTES, apply_overrides, parse_override, read_yaml
from koopsumo.config.vtypes import _admits_bool
from koopsumo.errors import ConfigError


def _message(fn: Any, *args: Any) -> str:
    with pytest.raises(ConfigError) as exc:
        fn(*args)
    return str(exc.value)


# ---- overrides name where they come from -------------------------------------------
def test_overrides_name_the_set_option_and_fill_default_blocks() -> None:
    assert _message(parse_override, "duration") == "--set 'duration': expected key=value, e.g. --set duration=60"
    assert _message(apply_overrides, {"x": 1}, ["x.y=3"]) == (
        "--set 'x.y': x is 1, not a mapping; allowed: keys that lead through mappings"
    )
    # a key of a block the file does not give: the block is the default's (the paper's car), one key changed
    car = apply_overrides({}, ["vtypes.car.T=1.5"])["vtypes"]["car"]
    assert car == {"a": 1.13, "b": 4.0, "s0": 8.16, "T": 1.5, "v0": 35.96, "delta": 4.0, "length": 4.24}


# ---- files ---------------------------------------------------------------------------
def test_file_messages_word_for_word(tmp_path: Path) -> None:
    assert _message(read_yaml, tmp_path, "sweep file") == (
        f"sweep file: {str(tmp_path)!r} is a folder; allowed: a path to a .yaml file"
    )
    gone = tmp_path / "gone.yaml"
    assert _message(read_yaml, gone, "sweep file") == (
        f"sweep file: {str(gone)!r} does not exist; allowed: a path to a .yaml file"
    )
    assert _message(load_scenario, tmp_path) == (
        f"scenario file: {str(tmp_path)!r} is a folder; allowed: a path to a .yaml file"
    )
    # the shipped names offered are the top-level scenarios of sumo_scenarios/ (large.yaml, small.yaml)
    assert _message(load_scenario, gone) == (
        f"scenario file: {str(gone)!r} does not exist; allowed: a path to a .yaml file "
        "or a shipped scenario name (large, small)"
    )


def test_invalid_yaml_names_the_first_line_of_the_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text("a: [1, 2\n")  # PyYAML: "while parsing a flow sequence" / in ... / expected ',' or ']'
    assert _message(read_yaml, bad, "scenario file") == (
        f"scenario file: {str(bad)!r} is not valid YAML (while parsing a flow sequence)"
    )
    binary = tmp_path / "bin.yaml"
    binary.write_bytes(b"\xff\xfe\x00a")
    assert _message(read_yaml, binary, "scenario file") == (
        f"scenario file: {str(binary)!r} is not valid YAML "
        "('utf-8' codec can't decode byte 0xff in position 0: invalid start byte)"
    )
    listkey = tmp_path / "k.yaml"
    listkey.write_text("? [a, b]\n: 1\n")  # a list as a key: YAML allows it, a mapping cannot hold it
    assert _message(read_yaml, listkey, "x") == f"x: {str(listkey)!r} is not valid YAML (while constructing a mapping)"


@pytest.mark.parametrize(
    ("text", "dup"),
    [
        ("duration: 30\nvehicles:\n  count: 3\n  count: 5\n", "line 4: duplicate key 'count' (first at line 3)"),
        ("a: 1\nb: 2\na: 3\na: 4\n", "line 3: duplicate key 'a' (first at line 1)"),
        ("1: x\n2: y\n1: z\n", "line 3: duplicate key 1 (first at line 1)"),
        ("outer:\n  - k: 1\n    j: 2\n    k: 3\n", "line 4: duplicate key 'k' (first at line 2)"),
    ],
)
def test_duplicate_keys_name_both_lines(tmp_path: Path, text: str, dup: str) -> None:
    p = tmp_path / "d.yaml"
    p.write_text(text)
    assert _message(read_yaml, p, "scenario file") == (
        f"scenario file: {str(p)!r} {dup}; allowed: each key once per mapping"
    )


def test_the_same_key_in_two_mappings_is_no_duplicate(tmp_path: Path) -> None:
    p = tmp_path / "ok.yaml"
    p.write_text("a: {k: 1}\nb: {k: 2}\nc: [{k: 3}, {k: 4}]\n")
    assert read_yaml(p, "x") == {"a": {"k": 1}, "b": {"k": 2}, "c": [{"k": 3}, {"k": 4}]}


def test_yaml_size_limit_is_inclusive(tmp_path: Path) -> None:
    """MAX_YAML_BYTES = 2 000 000: a file of exactly that size is read (a comment: None);
    one of 2 250 001 bytes is 2.250001 MB, shown as 2.3."""
    assert MAX_YAML_BYTES == 2_000_000
    p = tmp_path / "big.yaml"
    p.write_text("#" * MAX_YAML_BYTES)
    assert read_yaml(p, "x") is None
    p.write_text("#" * 2_250_001)
    assert _message(read_yaml, p, "training file") == (
        f"training file: {str(p)!r} is 2.3 MB; allowed: at most 2 MB "
        "(data belongs in a CSV or Parquet file that the YAML names)"
    )


# ---- the scenario's own checks -------------------------------------------------------
def test_initial_speed_auto_is_the_heads_speed_at_zero_rounded_to_micrometres() -> None:
    """A sinusoid from t = 0: v(0) = v0 - 5 sin(0) = 20.1234567, kept to 6 decimals;
    at t = 1 it would be 20.12 - 5 sin(0.5) = 17.73."""
    head = {"type": "sinusoid", "v0": 20.1234567, "amplitude": 5.0, "omega": 0.5, "t_start": 0.0}
    sc = scenario_from_dict({"duration": 10, "vehicles": {"count": 2}, "head": head, "initial_speed": "auto"})
    assert sc.initial_speed == 20.123457
    brake = {"type": "brake", "v0": 12.5, "t_start": 0.0, "decel": 2.0, "depth": 5.0}
    assert scenario_from_dict({"vehicles": {"count": 1}, "head": brake, "initial_speed": "auto"}).initial_speed == 12.5


#: a car whose equilibrium gap is easy by hand: at 15 m/s (2 + 15) / sqrt(1 - (15/25)^2) = 21.25 m
EASY_CAR = {"a": 1.0, "b": 2.0, "s0": 2.0, "T": 1.0, "v0": 25.0, "delta": 2.0, "length": 5.0}


def test_road_length_margin_by_hand() -> None:
    """Head (5 m) + gap 21.25 m + one car (5 m) = 31.25 m; with the 50 m margin a road of
    81.25 m is just long enough, 81.2 m is not."""
    base = {"duration": 10, "initial_speed": 15, "vtypes": {"car": EASY_CAR}, "vehicles": {"order": [{}]}}
    assert scenario_from_dict({**base, "road": {"length": 81.25}}).road.length == 81.25
    assert _message(scenario_from_dict, {**base, "road": {"length": 81.2}}) == (
        "road.length: 81.2 is shorter than the platoon (31 m + 50 m margin); allowed: > 81 or 'auto'"
    )


def test_missing_vehicles_word_for_word() -> None:
    assert _message(scenario_from_dict, {}) == (
        "vehicles: required key is missing; allowed: a vehicles section, or a sumo section for your own SUMO network"
    )


def _files(d: Path) -> None:
    for name in ("a.sumocfg", "n.net.xml", "r.rou.xml"):
        (d / name).write_text("<x/>")
    (d / "folder.net.xml").mkdir()


def test_sumo_file_checks_word_for_word(tmp_path: Path) -> None:
    _files(tmp_path)
    cav = {"share": 0.2}
    both = {"duration": 10, "sumo": {"config": "a.sumocfg", "net": "n.net.xml", "cav": cav}}
    assert _message(scenario_from_dict, both, tmp_path) == (
        "sumo.net: not allowed together with sumo.config; allowed: config, or net + routes"
    )
    for net, what in (("gone.net.xml", "does not exist"), ("folder.net.xml", "is a folder")):
        d = {"duration": 10, "sumo": {"net": net, "routes": "r.rou.xml", "cav": cav}}
        assert _message(scenario_from_dict, d, tmp_path) == (
            f"sumo.net: {net!r} {what} (resolved against {tmp_path}); allowed: a path to an existing file"
        )


# ---- a YAML true/false only where the key takes a bool ---------------------------------
@pytest.mark.parametrize(
    ("ann", "admits"),
    [
        (bool, True),
        (Any, True),
        (object, True),
        (type(None), False),
        (int, False),
        (float, False),
        (str, False),
        (dict, True),  # a mapping of anything (controller params)
        (Literal[True, "x"], True),
        (Literal["a", "b"], False),
        (int | None, False),
        (bool | None, True),
        (float | Literal["auto"], False),
        (list[str], False),
        (list[bool], True),
        (dict[str, Any], True),
        (typing.List, True),  # noqa: UP006 (a bare generic: nothing says it is no bool)
    ],
)
def test_which_annotations_admit_a_bool(ann: Any, admits: bool) -> None:
    assert _admits_bool(ann) is admits


def test_bools_through_the_schema() -> None:
    base = {"duration": 10, "vehicles": {"count": 2}}
    assert _message(scenario_from_dict, {**base, "seed": True}).startswith("seed: true is not allowed")
    assert _message(scenario_from_dict, {**base, "road": {"length": False}}).startswith("road.length: false")
    sc = scenario_from_dict({**base, "outputs": {"fcd": False}, "controller": {"params": {"flag": True}}})
    assert sc.outputs.fcd is False and sc.controller.params == {"flag": True}


def test_initial_speed_auto_of_a_trace_read_from_the_scenarios_folder(tmp_path: Path, monkeypatch) -> None:
    """A trace 17.5 m/s at 0 s, 20 m/s at 10 s: auto takes 17.5; with time_offset 5 the run's
    t = 0 is the trace's 5 s, half way: 18.75. Without base_dir the trace's path is taken
    against the current folder."""
    (tmp_path / "trace.csv").write_text("t,speed\n0,17.5\n10,20\n")
    d = {
        "duration": 10,
        "vehicles": {"count": 2},
        "initial_speed": "auto",
        "head": {"type": "trace", "file": "trace.csv"},
    }
    assert scenario_from_dict(d, base_dir=tmp_path).initial_speed == 17.5
    shifted = {**d, "head": {**d["head"], "time_offset": 5.0}}
    assert scenario_from_dict(shifted, base_dir=tmp_path).initial_speed == 18.75
    monkeypatch.chdir(tmp_path)
    assert scenario_from_dict(d).initial_speed == 17.5


def test_scenario_defaults_are_a_fresh_copy_each_time() -> None:
    """The default scenario as a mapping (the paper's car T 1.13 s); changing one copy
    changes neither the next copy nor what overrides fill missing blocks from."""
    from koopsumo.config.loading import scenario_defaults

    d = scenario_defaults()
    assert d["vtypes"]["car"]["T"] == 1.13 and d["safety"]["b_safe"] == 4.0
    d["vtypes"]["car"]["T"] = 99.0
    assert scenario_defaults()["vtypes"]["car"]["T"] == 1.13
    assert apply_overrides({}, ["vtypes.car.a=2"])["vtypes"]["car"]["T"] == 1.13
