"""Scenario validation: every bad input is one ConfigError line, exit 2, nothing written."""

from __future__ import annotations

from pathlib import Path

import pytest

from koopsumo.config import load_scenario, scenario_from_dict
from koopsumo.errors import ConfigError
from koopsumo.run import main

BASE = {"vehicles": {"count": 10, "penetration": 0.2, "truck_share": 0.2}, "duration": 30}


def _err(data: dict, tmp_path: Path | None = None) -> str:
    with pytest.raises(ConfigError) as ei:
        scenario_from_dict(data, base_dir=tmp_path or ".")
    msg = str(ei.value)
    assert "\n" not in msg
    return msg


def test_defaults_fill_in():
    sc = scenario_from_dict(BASE)
    assert sc.dt == 0.12 and sc.head.type == "sinusoid" and sc.head.omega == 0.1667
    roles = [v.role for v in sc.platoon()]
    assert roles[0] == "cav" and roles.count("cav") == 2
    assert [v.type for v in sc.platoon()].count("truck") == 2


@pytest.mark.parametrize(
    "placement,expect",
    [
        ("front", [1, 2]),
        ("rear", [9, 10]),
        ("middle", [5, 6]),
        ("uniform", [1, 6]),
    ],
)
def test_placements(placement, expect):
    sc = scenario_from_dict({**BASE, "vehicles": {**BASE["vehicles"], "placement": placement}})
    assert [v.index for v in sc.platoon() if v.role == "cav"] == expect


@pytest.mark.parametrize(
    "patch,needle",
    [
        ({"vehicles": {"count": 10, "penetration": 1.5}}, "vehicles.penetration: 1.5"),
        ({"duration": -1}, "duration: -1"),
        ({"dt": 0}, "dt: 0"),
        ({"vehicles": {"count": 10, "bogus": 1}}, "vehicles.bogus: unknown key; allowed:"),
        ({"colour": "red"}, "colour: unknown key"),
        ({"vehicles": {"count": "ten"}}, "vehicles.count: 'ten'"),
        ({"vehicles": {"count": 10, "placement": "left"}}, "vehicles.placement: 'left'"),
        ({"head": {"type": "square"}}, "head: unknown type 'square'"),
        ({"head": {"type": "brake", "depth": 30}}, "depth 30.0 exceeds v0"),
        ({"road": {"length": 500}, "vehicles": {"count": 50}}, "road.length: 500"),
        ({"head": {"type": "trace", "file": "missing.csv"}}, "head.file:"),
        ({"controller": {"type": "nonexistent"}}, None),
    ],
)
def test_bad_values(patch, needle):
    data = {**BASE, **patch}
    if needle is None:  # unknown controller: caught when the run builds it
        sc = scenario_from_dict(data)
        from koopsumo.control.base import make_controller

        with pytest.raises(ConfigError, match=r"controller\.type: unknown controller 'nonexistent'; allowed:"):
            make_controller(sc.controller.type, {}, sc)
        return
    assert needle in _err(data)


def test_malformed_trace(tmp_path):
    (tmp_path / "bad.csv").write_text("time,velocity\n0,25\n1,24\n")
    assert "lacks column" in _err({**BASE, "head": {"type": "trace", "file": "bad.csv"}}, tmp_path)
    (tmp_path / "dec.csv").write_text("t,speed\n0,25\n0,24\n")
    assert "not strictly increasing" in _err({**BASE, "head": {"type": "trace", "file": "dec.csv"}}, tmp_path)
    (tmp_path / "ok.csv").write_text("t,speed\n0,25\n10,20\n20,25\n")
    sc = scenario_from_dict({**BASE, "head": {"type": "trace", "file": "ok.csv"}}, tmp_path)
    from koopsumo.sim.profiles import make_profile

    assert make_profile(sc).speed(5.0) == pytest.approx(22.5)


def test_overrides(small_yaml):
    sc = load_scenario(small_yaml, ["controller.type=none", "duration=60", "head.omega=0.1"])
    assert sc.duration == 60 and sc.head.omega == 0.1


@pytest.mark.parametrize(
    "args,needle",
    [
        (["--set", "vehicles.penetration=2"], "vehicles.penetration: 2"),
        (["--set", "duration=0"], "duration: 0"),
        (["--set", "controller.type=warp"], "unknown controller 'warp'"),
        (["--set", "nonsense"], "expected key=value"),
        (["--set", "controller.params.model=/nonexistent/model"], None),
    ],
)
def test_cli_bad_input_exit2_nothing_written(small_yaml, tmp_path, capsys, args, needle):
    out = tmp_path / "out"
    if needle is None:  # 'none' takes no params: a clear error too
        args = ["--set", "controller.params.model=/nonexistent/model"]
    code = main([str(small_yaml), "--out", str(out), "--quiet", *args])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert err.startswith("error: ") and "\n" not in err
    if needle:
        assert needle in err
    assert not out.exists() and not any(tmp_path.iterdir())


def test_cli_missing_file(tmp_path, capsys):
    assert main([str(tmp_path / "nope.yaml"), "--quiet"]) == 2
    assert "does not exist" in capsys.readouterr().err
    (tmp_path / "bad.yaml").write_text("vehicles: [unclosed\n")
    assert main([str(tmp_path / "bad.yaml"), "--quiet"]) == 2
    assert "not valid YAML" in capsys.readouterr().err


def test_switching_a_typed_block_drops_old_keys(small_yaml):
    sc = load_scenario(small_yaml, ["head.type=brake", "head.depth=20", "head.decel=5"])
    assert sc.head.type == "brake" and sc.head.depth == 20 and sc.head.decel == 5
    sc = load_scenario(small_yaml, ["head.omega=0.1"])  # same type: keys merge
    assert sc.head.amplitude == 5 and sc.head.omega == 0.1
