"""adapkooppc in the real libsumo loop (short runs of the small scenario)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from koopsumo.config import CAR, load_scenario
from koopsumo.control.adapkooppc import AdapKoopPC
from koopsumo.predictor.linear_idm import LinearIdmKoopman

REPO_ROOT = Path(__file__).resolve().parents[1]

SMALL = REPO_ROOT / "sumo_scenarios" / "small.yaml"
#: shipped model first; the random dev model only proves the plumbing
MODELS = ("adapkoopnet", "s-adapkoopnet", "_dev_random")


def first_model() -> Path | None:
    folder = REPO_ROOT / "trained_models"
    found = {p.name.lower(): p for p in folder.iterdir() if (p / "card.json").is_file()} if folder.is_dir() else {}
    return next((found[m] for m in MODELS if m in found), None)


@pytest.mark.slow
def test_runner_closed_loop_small_no_collisions(tmp_path):
    model = first_model()
    if model is None:
        pytest.skip("no trained model under trained_models/ (adapkoopnet or _dev_random)")
    from koopsumo.runtime import run_scenario

    sc = load_scenario(
        SMALL,
        [
            "duration=30",
            "outputs.plots=false",
            "outputs.fcd=false",
            "outputs.parquet=false",
            "controller.type=adapkooppc",
            f"controller.params.model={model}",
        ],
    )
    m = run_scenario(sc, tmp_path / "run", progress=False)
    assert not m["partial"], m.get("error")
    assert m["collisions"] == 0
    assert m["steps"] == 250
    assert m["adapkooppc_model"]
    for phase in ("encode", "assemble", "solve", "total"):
        assert m["controller_ms"][phase]["median"] > 0
    assert m["solver_failures"] <= m["steps"] * m["n_cav"]


def run_loop(params: dict, duration: float = 20.0) -> tuple[AdapKoopPC, np.ndarray, int]:
    """The runtime's step loop with the linearised-IDM model: (controller, speeds after
    4.8 s, collisions)."""
    from koopsumo.runtime import simulate

    sc = load_scenario(SMALL, [f"duration={duration}"])
    c = AdapKoopPC(params, sc, model=LinearIdmKoopman(CAR.model_dump(), v_eq=25.0, dt=sc.dt))
    speeds = []

    def keep(k, systems):
        obs = systems[0].obs
        if obs.t >= 4.8:
            speeds.append(obs.speed.copy())

    res = simulate(sc, controller=c, on_step=keep)
    assert res.controller is c
    return c, np.array(speeds), res.collisions


def uncontrolled_speeds(duration: float) -> np.ndarray:
    """Speeds after 4.8 s of the same scenario with every vehicle on SUMO's IDM."""
    import tempfile

    from koopsumo.sim.session import SumoSession

    sc = load_scenario(SMALL, [f"duration={duration}"])
    speeds = []
    with tempfile.TemporaryDirectory() as tmp, SumoSession(sc, Path(tmp)) as sim:
        for _ in range(sim.n_steps):
            obs = sim.observe()
            sim.step()
            if obs.t >= 4.8:
                speeds.append(obs.speed.copy())
    return np.array(speeds)


@pytest.mark.slow
def test_linear_idm_closed_loop_damps_the_wave():
    c, v, collisions = run_loop({}, duration=40.0)
    assert collisions == 0
    assert c.summary()["solver_failures"] == 0
    # against the same platoon without control (in which the first CAV's slot swings
    # 0.90 and the tail 0.51 of the head's std): the first CAV (index 1) and the tail
    # oscillate clearly less than they do there
    v_none = uncontrolled_speeds(duration=40.0)
    assert v[:, 1].std() < 0.85 * v_none[:, 1].std()
    assert v[:, -1].std() < 0.75 * v_none[:, -1].std()


@pytest.mark.slow
@pytest.mark.parametrize("params", [{"partition": "per_cav"}, {"communication": "follower_only"}])
def test_partitioned_modes_run_cleanly(params):
    c, _, collisions = run_loop(params, duration=12.0)
    assert collisions == 0
    assert c.summary()["solver_failures"] == 0
    assert c.stats()["n_systems"] == 2


@pytest.mark.slow
def test_warm_start_cuts_iterations_in_closed_loop():
    iters = {}
    for warm in (True, False):
        c, _, _ = run_loop({"warm_start": warm}, duration=20.0)
        iters[warm] = c.summary()["iterations_total"]
    assert iters[True] < iters[False], iters
