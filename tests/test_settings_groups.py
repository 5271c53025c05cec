"""Controller settings: typed all the way (no string look-ups in koopsumo/control), each
default written once (compared with every place that keeps a copy), the flat keys of
0.5 moved to their groups with one deprecation line, presets laid group by group."""

from __future__ import annotations

import ast
import inspect
import logging
from pathlib import Path

import numpy as np
import osqp
import pytest
import scipy.sparse as sp

from koopsumo.config.sections import Safety
from koopsumo.control import settings as settings_mod
from koopsumo.control.adapkooppc.settings import AdapKoopPCSettings, parse_params
from koopsumo.control.basic_mpc import BasicMpcSettings
from koopsumo.control.deep_lcc.core import DEEP_LCC_OSQP, DeepLccSettings
from koopsumo.control.deep_lcc.settings import DeepLccParams, DeepLccSolver
from koopsumo.control.envelope import SpacingPolicy, StallMonitor, filter_params
from koopsumo.control.lti_mpc import LtiMpcSettings
from koopsumo.control.safety import SafetyFilter
from koopsumo.control.setting_groups import EnvelopeSettings, SolverSettings
from koopsumo.control.settings import ControllerSettings, parse_settings
from koopsumo.errors import ConfigError
from koopsumo.predictor.mpc_problem import MpcBounds, MpcWeights
from koopsumo.predictor.qp.backends import OSQP_DEFAULTS

CONTROL = Path(__file__).resolve().parents[1] / "koopsumo" / "control"
MPCS = {
    "adapkooppc": AdapKoopPCSettings,
    "basic_mpc": BasicMpcSettings,
    "lti_mpc": LtiMpcSettings,
    "deep_lcc": DeepLccParams,
}

#: names a controller keeps its settings under (``cfg``, ``self.cfg``, ...)
SETTINGS_NAMES = {"cfg", "settings", "params", "p"}


def _settings_expr(node: ast.AST) -> bool:
    if isinstance(node, ast.Name):
        return node.id in SETTINGS_NAMES - {"p"}
    return isinstance(node, ast.Attribute) and node.attr in SETTINGS_NAMES and isinstance(node.value, ast.Name)


def string_lookups(source: str) -> list[str]:
    """Settings read by string key: ``cfg["k"]``, ``self.cfg.get("k")``, a settings object
    turned into a dict (``cfg.model_dump()``) and any name bound to one."""
    tree = ast.parse(source)
    dumped = {
        t.id
        for node in ast.walk(tree)
        if isinstance(node, ast.Assign)
        for t in node.targets
        if isinstance(t, ast.Name)
        and isinstance(node.value, ast.Call)
        and isinstance(node.value.func, ast.Attribute)
        and node.value.func.attr == "model_dump"
    }
    out = []
    for node in ast.walk(tree):
        target = None
        if (
            isinstance(node, ast.Subscript)
            and isinstance(node.slice, ast.Constant)
            and isinstance(node.slice.value, str)
        ):
            target = node.value
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute):
            if node.func.attr == "get" and node.args and isinstance(node.args[0], ast.Constant):
                target = node.func.value
            elif node.func.attr == "model_dump" and _settings_expr(node.func.value):
                out.append(f"line {node.lineno}: settings turned into a dict")
        if target is not None and (_settings_expr(target) or (isinstance(target, ast.Name) and target.id in dumped)):
            out.append(f"line {node.lineno}: {ast.unparse(node)}")
    return out


def test_the_scan_finds_the_look_ups_of_0_5() -> None:
    old = (
        "class C:\n"
        "    def __init__(self, params):\n"
        "        self.cfg = c = self.settings.model_dump()\n"
        "        n = c['horizon']\n"
        "        tau = self.cfg['v_ref_tau']\n"
        "        w = self.cfg.get('r_u')\n"
        "        p = cfg.model_dump()\n"
        "        k = p['t_ini']\n"
    )
    found = string_lookups(old)
    assert len(found) == 6, found  # two model_dump calls, c[..], self.cfg[..], .get, p[..]
    assert string_lookups("x = obs.idm[i]['v0']\nq = self.cfg.weights.r_u\n") == []


def test_no_controller_reads_its_settings_by_string_key() -> None:
    files = sorted(CONTROL.rglob("*.py"))
    assert len(files) > 20
    found = {str(f.relative_to(CONTROL)): string_lookups(f.read_text()) for f in files}
    assert {k: v for k, v in found.items() if v} == {}


def _leaf_defaults(model: type[ControllerSettings], prefix: str = "") -> dict[str, object]:
    out: dict[str, object] = {}
    for key, field in model.model_fields.items():
        ann = field.annotation
        if isinstance(ann, type) and issubclass(ann, ControllerSettings):
            out.update(_leaf_defaults(ann, f"{prefix}{key}."))
        else:
            out[prefix + key] = field.default
    return out


def test_mpc_weights_and_bounds_carry_the_papers_values_of_the_settings() -> None:
    paper = parse_params({"preset": "paper"})
    w, pw = MpcWeights(), paper.weights
    assert (w.q_cav_v, w.q_hdv_dv, w.r_u, w.slack) == (pw.q_cav_v, pw.q_hdv_dv, pw.r_u, pw.slack)
    bw = BasicMpcSettings().weights
    assert (w.q_cav_v, w.r_u, w.slack) == (bw.q_cav_v, bw.r_u, bw.slack)
    b, ab, bb = MpcBounds(), AdapKoopPCSettings().bounds, BasicMpcSettings().bounds
    for key in ("h_min", "h_max", "v_min", "a_min", "u_min", "u_max"):
        assert getattr(b, key) == getattr(ab, key), key
        if key in type(bb).model_fields:
            assert getattr(b, key) == getattr(bb, key), key
    # a_max: each CAV's own accel by default; the paper's 6 with preset: paper
    assert ab.a_max == bb.a_max == "auto"
    assert b.a_max == paper.bounds.a_max == BasicMpcSettings(preset="paper").bounds.a_max == 6.0


def test_envelope_defaults_are_the_spacing_policy_and_stall_monitor_defaults() -> None:
    env, pol = EnvelopeSettings(), SpacingPolicy()
    assert env.spacing_policy(pol.h_min, pol.h_max) == pol
    assert (pol.h_min, pol.h_max) == (AdapKoopPCSettings().bounds.h_min, AdapKoopPCSettings().bounds.h_max)
    assert (pol.h_min, pol.h_max) == (LtiMpcSettings().bounds.s_min, LtiMpcSettings().bounds.s_max)
    assert inspect.signature(StallMonitor).parameters["stall_s"].default == env.stall_s


def test_safety_fallbacks_are_the_config_defaults() -> None:
    s = Safety()
    assert filter_params(None) == (s.b_safe, s.reaction, s.min_gap)
    sig = inspect.signature(SafetyFilter).parameters
    for key in ("b_safe", "min_gap", "reaction", "a_max", "a_min"):
        assert sig[key].default == getattr(s, key), key


def _osqp_own_defaults() -> dict[str, object]:
    solver = osqp.OSQP()
    solver.setup(
        sp.csc_matrix(np.eye(1)), np.zeros(1), sp.csc_matrix(np.eye(1)), np.zeros(1), np.ones(1), verbose=False
    )
    st = solver.settings
    return {k: getattr(st, k) for k in ("scaling", "check_termination", "polishing", "warm_starting", "max_iter")}


def test_solver_defaults_are_koopsumos_osqp_defaults() -> None:
    opts, own = SolverSettings().osqp_options(), _osqp_own_defaults()
    for key in ("eps_abs", "eps_rel", "max_iter", "polishing", "warm_starting"):
        assert opts[key] == OSQP_DEFAULTS[key], key
    for key in ("scaling", "check_termination"):
        assert opts[key] == own[key], key
    assert SolverSettings(backend="daqp").osqp_options() == {}
    assert SolverSettings(time_limit=0.5).osqp_options()["time_limit"] == 0.5
    assert "time_limit" not in opts  # 0: OSQP's own (none)


def test_deep_lcc_core_reads_the_controllers_defaults() -> None:
    core, ctl = DeepLccSettings(), DeepLccParams()
    w, b = ctl.weights, ctl.bounds
    assert (core.weight_v, core.weight_s, core.weight_u, core.lambda_g, core.lambda_y) == (
        w.v,
        w.s,
        w.u,
        w.lambda_g,
        w.lambda_y,
    )
    assert (core.u_min, core.u_max) == (b.u_min, b.u_max)
    assert core.osqp == DEEP_LCC_OSQP == DeepLccSolver().osqp_options() == ctl.solver.osqp_options()
    assert (core.t_ini, core.horizon) == (20, 50)  # the reference's at 0.05 s, not the controller's


@pytest.mark.parametrize("name", sorted(MPCS))
def test_every_flat_key_of_0_5_lands_on_its_group_with_one_warning(name: str, caplog) -> None:
    model = MPCS[name]
    defaults = _leaf_defaults(model)
    settings_mod._WARNED.clear()
    for old, new in model.LEGACY.items():
        value = defaults[new]
        parts = new.split(".")
        nested: dict = {}
        cur = nested
        for p in parts[:-1]:
            cur = cur.setdefault(p, {})
        cur[parts[-1]] = value
        with caplog.at_level(logging.WARNING, logger="koopsumo"):
            caplog.clear()
            a = parse_settings(model, name, {old: value})
            parse_settings(model, name, {old: value})  # once per key and process
        assert a == parse_settings(model, name, nested), old
        lines = [r.getMessage() for r in caplog.records]
        assert lines == [
            f"warning: controller.params.{old} is deprecated (0.6); use controller.params.{new} (CHANGELOG)"
        ], old


def test_an_old_key_beside_its_new_one_is_refused() -> None:
    with pytest.raises(ConfigError, match=r"^controller\.params\.r_u: given twice \(also as weights\.r_u\)"):
        parse_params({"r_u": 1.0, "weights": {"r_u": 2.0}})


def test_flat_values_still_change_the_controller() -> None:
    cfg = parse_params({"v_ref_tau": 5, "solver": "osqp", "max_iter": 7, "communication": "follower_only"})
    assert (cfg.reference.tau, cfg.solver.backend, cfg.solver.max_iter) == (5.0, "osqp", 7)
    assert cfg.systems.communication == "follower_only"


@pytest.mark.parametrize(
    "params, message",
    [
        (
            {"weights": {"rho": 1}},
            "controller.params.weights.rho: unknown key for 'adapkooppc'; allowed: q_cav_v, q_hdv_dv, r_u, slack",
        ),
        ({"weights": 3}, "controller.params.weights: 3 is not allowed for 'adapkooppc'; allowed: a mapping of q_cav_v"),
        (
            {"reference": {"tau": -1}},
            "controller.params.reference.tau: -1.0 is not allowed for 'adapkooppc'; allowed: >= 0",
        ),
        ({"solver": {"backend": "cplex"}}, "controller.params.solver.backend: 'cplex' is not allowed"),
        ({"bounds": {"v_max": "fast"}}, "controller.params.bounds.v_max: 'fast' is not allowed"),
    ],
)
def test_nested_errors_name_the_dotted_key(params: dict, message: str) -> None:
    with pytest.raises(ConfigError) as exc:
        parse_params(params)
    assert str(exc.value).startswith(message) and "\n" not in str(exc.value)


def test_a_preset_fills_each_group_key_by_key() -> None:
    cfg = parse_params({"preset": "paper", "weights": {"r_u": 3}, "reference": {"ahead": 50}})
    assert (cfg.weights.r_u, cfg.weights.q_hdv_dv, cfg.weights.q_cav_v) == (3.0, 20.0, 10.0)
    assert (cfg.reference.ahead, cfg.reference.tau, cfg.reference.brake_share) == (50.0, 0.0, 0.0)
    assert (cfg.envelope.gap_bounds, cfg.envelope.leader, cfg.envelope.safety_row) == ("paper", "hold", False)
    assert cfg.solver.max_iter == 4000 and cfg.solver.eps_abs == 1e-4


def test_paper_presets_of_the_lcc_mpcs() -> None:
    lti, deep = LtiMpcSettings(preset="paper"), DeepLccParams(preset="paper")
    for cfg in (lti, deep):
        assert (cfg.envelope.gap_bounds, cfg.envelope.leader, cfg.envelope.safety_row) == ("paper", "hold", False)
        assert cfg.bounds.soft is False
    assert (lti.solver.scaling, lti.solver.max_iter) == (10, 4000)
    assert (deep.solver.max_iter, deep.solver.check_termination) == (10000, 5)
    assert BasicMpcSettings(preset="paper").envelope.gap_bounds == "paper"


def test_a_dotted_set_reaches_the_typed_group(small_yaml) -> None:
    from koopsumo.config import load_scenario
    from koopsumo.control.registry import make_controller

    sc = load_scenario(small_yaml, ["controller.type=basic_mpc", "controller.params.weights.r_u=3"])
    ctl = make_controller(sc.controller.type, sc.controller.params, sc)
    assert ctl.cfg.weights.r_u == 3.0 and ctl.cfg.weights.q_cav_v == 10.0
