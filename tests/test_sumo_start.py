"""Real SUMO configurations start under koopsumo as they start under ``sumo -c``:
a config whose ``begin`` is late in the day (here 25200 s, 07:00), and a bad extra
SUMO option reported with SUMO's own reason."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
import sumolib
import yaml
from conftest import netconvert

ROOT = Path(__file__).resolve().parents[1]
IDM = 'carFollowModel="IDM" accel="1.13" decel="4" minGap="8.16" tau="1.13" maxSpeed="30" length="4.24"'


def make_city(d: Path, begin: str = "25200", end: str = "25260") -> Path:
    """A 700 m two-edge road whose traffic starts at 07:00 (begin 25200 s)."""
    netconvert(
        d,
        "city.net.xml",
        '<nodes><node id="A" x="0" y="0"/><node id="B" x="400" y="0"/><node id="C" x="700" y="0"/></nodes>',
        '<edges><edge id="ab" from="A" to="B" numLanes="1" speed="25"/>'
        '<edge id="bc" from="B" to="C" numLanes="1" speed="25"/></edges>',
    )
    (d / "city.rou.xml").write_text(
        f'<routes><vType id="car" {IDM}/><vType id="cav" {IDM}/>'
        '<vTypeDistribution id="mix" vTypes="car cav" probabilities="0.7 0.3"/>'
        '<route id="r" edges="ab bc"/>'
        '<flow id="f" type="mix" route="r" begin="25200" end="25250" period="2.5" departSpeed="desired"/>'
        "</routes>"
    )
    (d / "city.sumocfg").write_text(
        '<configuration><input><net-file value="city.net.xml"/><route-files value="city.rou.xml"/></input>'
        f'<time><begin value="{begin}"/><end value="{end}"/></time></configuration>'
    )
    return d / "city.sumocfg"


def write_run_yaml(d: Path, **sumo) -> Path:
    doc = {
        "name": "city",
        "seed": 1,
        "outputs": {"plots": False, "parquet": False, "fcd": False},
        "sumo": {"config": "city.sumocfg", "cav": {"vtype": "cav"}, **sumo},
    }
    (d / "run.yaml").write_text(yaml.safe_dump(doc))
    return d / "run.yaml"


def cli(*args: str, timeout: float = 240) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "koopsumo.run", *args], capture_output=True, text=True, cwd=ROOT, timeout=timeout
    )


def test_sumocfg_with_late_begin_runs_as_under_sumo(tmp_path):
    cfg = make_city(tmp_path)
    plain = subprocess.run(
        [sumolib.checkBinary("sumo"), "-c", str(cfg), "--no-step-log", "true"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert plain.returncode == 0, plain.stderr  # the config itself is fine for SUMO
    res = cli(str(write_run_yaml(tmp_path)), "--out", str(tmp_path / "out"), "--quiet")
    assert res.returncode == 0, res.stderr
    m = json.loads((tmp_path / "out" / "metrics.json").read_text())
    assert m["partial"] is False
    # the run simulated the config's own time window, 07:00 to 07:01 (begin 25200 s)
    t = [float(line.split(",", 1)[0]) for line in (tmp_path / "out" / "trajectories.csv").read_text().splitlines()[1:]]
    assert t and 25200.0 < min(t) and max(t) <= 25260.0 + 1e-6, (min(t, default=None), max(t, default=None))


def test_clock_time_begin_runs(tmp_path):
    """SUMO also accepts begin as h:m:s; the preflight must pass it through as SUMO reads it."""
    cfg = make_city(tmp_path, begin="7:00:00", end="7:01:00")
    plain = subprocess.run(
        [sumolib.checkBinary("sumo"), "-c", str(cfg), "--no-step-log", "true"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    if plain.returncode != 0:
        pytest.skip("this SUMO version does not read h:m:s times")
    res = cli(str(write_run_yaml(tmp_path)), "--out", str(tmp_path / "out"), "--quiet")
    assert res.returncode == 0, res.stderr


def test_bad_sumo_option_shows_sumos_reason(tmp_path):
    make_city(tmp_path)
    yml = write_run_yaml(tmp_path, options=["--step-method.ballistic", "maybe"])
    res = cli(str(yml), "--out", str(tmp_path / "out"), "--quiet")
    assert res.returncode == 2, res.stderr
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "Traceback" not in res.stderr, res.stderr
    assert "not a valid bool" in lines[0] and "Quitting" not in lines[0], lines[0]
    assert not (tmp_path / "out").exists()
