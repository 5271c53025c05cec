"""Contract of every registered controller: settings declared on the class and
validated (unknown keys refused with the allowed list), reset / act / stats / summary
on a constructed observation of the small scenario's platoon in equilibrium."""

from __future__ import annotations

import json

import numpy as np
import pytest
from conftest import platoon_observation

from koopsumo.config import load_scenario
from koopsumo.control.registry import BUILTIN, available, make_controller, resolve
from koopsumo.control.settings import ControllerSettings
from koopsumo.errors import ConfigError
from koopsumo.idm import equilibrium_gap
from koopsumo.observation import Observation

TIMING_KEYS = ("encode_ms", "assemble_ms", "solve_ms", "total_ms")


def equilibrium_observation(sc, v: float = 25.0, H: int = 40) -> Observation:
    """The scenario's platoon at speed v [m/s], IDM equilibrium gaps, H steady steps."""
    plat = sc.platoon()
    gap = np.array([np.nan] + [equilibrium_gap(rv.idm, v) for rv in plat])
    return platoon_observation(sc, np.full(len(plat) + 1, v), gap, H=H)


@pytest.fixture(scope="module")
def scenario(small_yaml_path):
    return load_scenario(small_yaml_path)


@pytest.fixture(scope="module")
def small_yaml_path():
    from conftest import SCENARIOS

    return SCENARIOS / "small.yaml"


def _params(name: str, tmp) -> dict:
    return {"data": {"cache_dir": str(tmp), "T": 200}} if name == "deep_lcc" else {}


def test_builtin_names_resolve_lazily_to_classes_with_settings() -> None:
    assert set(BUILTIN) <= set(available())
    for name in BUILTIN:
        cls = resolve(name)
        assert issubclass(cls.Settings, ControllerSettings), name


CASES = [
    (n, pr)
    for n in sorted(BUILTIN)
    for pr in (("default", "paper") if "preset" in resolve(n).Settings.model_fields else ("default",))
]


@pytest.mark.parametrize("name, preset", CASES)
def test_controller_contract(name, preset, scenario, tmp_path_factory) -> None:
    params = _params(name, tmp_path_factory.mktemp(name))
    if preset != "default":
        params["preset"] = preset
    ctl = make_controller(name, params, scenario)
    obs = equilibrium_observation(scenario)
    ctl.reset(obs)
    cav_ids = {obs.ids[i] for i in obs.cav_indices}
    for _ in range(3):
        cmds = ctl.act(obs)
        st = ctl.stats()
    if getattr(ctl, "drives_cavs", True):
        assert set(cmds) == cav_ids
        # at equilibrium: hold speed within one step's bound; PI with saturation adds its
        # published catch-up speed (v_catch 1 m/s) at a gap above g_u = 30 m
        bound = 1.0 + 1e-9 if name == "pi_saturation" else 0.72
        for vid, v_cmd in cmds.items():
            assert np.isfinite(v_cmd) and abs(v_cmd - 25.0) < bound, (vid, v_cmd)
    else:
        assert cmds == {}
    for k in TIMING_KEYS:
        assert k in st and st[k] >= 0.0
    summ = ctl.summary()
    json.dumps(summ, default=str)
    assert summ.get("solver_failures", 0) == 0
    if getattr(ctl, "drives_cavs", True):  # every MPC counts stalls (issue #13)
        assert summ["stalls"] == 0 and "stall_time_s" in summ
    # every MPC counts the QPs it solved beside the ones that failed (issue #25): three
    # steps, one QP per step (one per CAV for basic_mpc; adapkooppc: one per system)
    per_step = {"basic_mpc": len(cav_ids), "lti_mpc": 1, "deep_lcc": 1, "adapkooppc": 1}
    if name in per_step:
        assert summ["solves"] == 3 * per_step[name], summ.get("solves")


@pytest.mark.parametrize("name", sorted(BUILTIN))
def test_unknown_key_is_refused_naming_the_allowed_keys(name, scenario) -> None:
    cls = resolve(name)
    with pytest.raises(ConfigError) as exc:
        make_controller(name, {"no_such_key": 1}, scenario)
    msg = str(exc.value)
    assert "\n" not in msg and msg.startswith("controller.params.no_such_key: unknown key")
    for key in cls.Settings.model_fields:
        assert key in msg


@pytest.mark.parametrize(
    "name, params, match",
    [
        ("basic_mpc", {"horizon": 0}, "controller.params.horizon: 0 is not allowed for 'basic_mpc'; allowed: > 0"),
        ("basic_mpc", {"weights": {"q_cav_v": True}}, "allowed: a finite number"),
        ("lti_mpc", {"bounds": {"s_min": 200.0}}, "allowed: < bounds.s_max"),
        ("lti_mpc", {"solver": {"backend": "cplex"}}, "allowed: osqp, daqp"),
        ("deep_lcc", {"weights": {"lambda_g": float("nan")}}, "weights.lambda_g"),
        ("adapkooppc", {"bounds": {"v_max": -1}}, "allowed: > 0 or auto"),
        ("adapkooppc", {"preset": "fast"}, "allowed: default, paper"),
    ],
)
def test_bad_values_are_one_line_config_errors(name, params, match, scenario) -> None:
    with pytest.raises(ConfigError, match=match.replace("(", r"\(").replace(")", r"\)")) as exc:
        make_controller(name, params, scenario)
    assert "\n" not in str(exc.value)


def test_a_user_class_is_named_by_module_and_class(scenario) -> None:
    ctl = make_controller("koopsumo.control.none:NoControl", {}, scenario)
    assert ctl.name == "none"
    with pytest.raises(ConfigError, match=r"cannot import 'no_such_pkg\.mod'"):
        make_controller("no_such_pkg.mod:Thing", {}, scenario)
    with pytest.raises(ConfigError, match="has no class 'Nope'"):
        make_controller("koopsumo.control.none:Nope", {}, scenario)
    with pytest.raises(ConfigError, match=r"unknown controller 'nonesuch'; allowed: .*adapkooppc"):
        make_controller("nonesuch", {}, scenario)


def test_builtin_controllers_are_found_by_their_marker(tmp_path):
    """A controller is added by one module with ``CONTROLLER = "Class"``: the registry
    reads the marker from the source (no import), module name = controller name."""
    from koopsumo.control.registry import _marker

    assert BUILTIN == {
        "adapkooppc": "koopsumo.control.adapkooppc.controller:AdapKoopPC",
        "basic_mpc": "koopsumo.control.basic_mpc:BasicMpc",
        "deep_lcc": "koopsumo.control.deep_lcc.controller:DeepLcc",
        "follower_stopper": "koopsumo.control.follower_stopper:FollowerStopper",
        "lti_mpc": "koopsumo.control.lti_mpc:LtiMpc",
        "none": "koopsumo.control.none:NoControl",
        "pi_saturation": "koopsumo.control.pi_saturation:PISaturation",
    }
    f = tmp_path / "mine.py"
    f.write_text('"""doc"""\nX = 1\nCONTROLLER = "Mine"\n')
    assert _marker(f) == "Mine"
    f.write_text("CONTROLLER = Mine\n")  # not a string: not a marker
    assert _marker(f) is None
