"""The head-type registry (schema + profile together) and the config package's layering."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import koopsumo
from koopsumo.config import HEADS, scenario_from_dict
from koopsumo.config.heads import HeadProfile
from koopsumo.errors import ConfigError

BASE = {"duration": 30, "vehicles": {"count": 3}}
EXAMPLES = {
    "sinusoid": {"type": "sinusoid", "v0": 20, "amplitude": 4},
    "constant": {"type": "constant", "v0": 18},
    "brake": {"type": "brake", "v0": 20, "depth": 10},
    "random": {"type": "random", "v0": 20, "seed": 3},
}


def test_every_registered_head_is_in_the_schema_and_builds_a_profile(tmp_path):
    import typing

    members = typing.get_args(typing.get_args(HeadProfile)[0])
    assert set(members) == set(HEADS.values())
    (tmp_path / "tr.csv").write_text("t,speed\n0,20.5\n10,20\n30,22\n")
    examples = {**EXAMPLES, "trace": {"type": "trace", "file": str(tmp_path / "tr.csv")}}
    assert set(examples) == set(HEADS), "add an example for a new head type"
    for name, head in examples.items():
        sc = scenario_from_dict({**BASE, "initial_speed": 20, "head": head})
        assert type(sc.head) is HEADS[name]
        prof = sc.head.profile(sc)
        v = [prof.speed(t) for t in (0.0, 5.0, 12.0, 29.0)]
        assert all(0.0 <= x <= 80.0 for x in v), (name, v)
        assert sc.road_length() > 0


def test_profiles_keep_their_values():
    sc = scenario_from_dict(
        {**BASE, "head": {"type": "brake", "v0": 25, "depth": 15, "t_start": 2, "decel": 3, "duration": 1, "accel": 1}}
    )
    p = sc.head.profile(sc)
    assert p.speed(1.0) == 25.0 and p.speed(4.0) == pytest.approx(19.0) and p.speed(7.5) == pytest.approx(10.0)
    sc = scenario_from_dict(
        {**BASE, "head": {"type": "sinusoid", "v0": 25, "amplitude": 5, "omega": 0.5, "t_start": 1.0}}
    )
    p = sc.head.profile(sc)
    assert p.speed(1.0 + 3.14159265) == pytest.approx(20.0) and p.speed(0.5) == 25.0


def test_unknown_head_type_lists_the_registry():
    with pytest.raises(ConfigError) as e:
        scenario_from_dict({**BASE, "head": {"type": "zigzag"}})
    for name in HEADS:
        assert name in str(e.value)


def test_unknown_key_of_a_head_lists_that_heads_keys():
    with pytest.raises(ConfigError, match=r"head.colour: unknown key; allowed: .*depth"):
        scenario_from_dict({**BASE, "head": {"type": "brake", "colour": 1}})


def test_config_imports_nothing_above_it():
    """config/ sits below data/, models/, sim/ ... : none of its modules (counting imports
    inside functions) may import a layer above it."""
    allowed = ("koopsumo.config", "koopsumo.errors", "koopsumo.observation", "koopsumo.idm", "koopsumo.writes")
    folder = Path(koopsumo.__file__).parent / "config"
    for f in folder.glob("*.py"):
        for node in ast.walk(ast.parse(f.read_text())):
            names = (
                [a.name for a in node.names]
                if isinstance(node, ast.Import)
                else [node.module or ""]
                if isinstance(node, ast.ImportFrom)
                else []
            )
            assert not isinstance(node, ast.ImportFrom) or node.level == 0, f"{f.name}: relative import"
            for n in names:
                if n.startswith("koopsumo"):
                    assert n == "koopsumo" or n.startswith(allowed), f"{f.name} imports {n}"
