"""Comparison report (python -m koopsumo.report) on real runs and a real sweep; the page
is opened in headless Chromium, which must decode every figure."""

from __future__ import annotations

import io
import os
import re
import shutil
import subprocess
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd
import pytest

from koopsumo.config import load_scenario
from koopsumo.report import main
from koopsumo.report.html import img, page
from koopsumo.runtime import run_scenario
from koopsumo.sweep import run_sweep
from koopsumo.sweeps.spec import expand_sweep

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = next((shutil.which(b) for b in ("chromium", "chromium-browser", "google-chrome") if shutil.which(b)), None)
NO_BROWSER = "no Chromium on PATH (Debian: apt-get install -y chromium)"
#: set (CI does) to make a missing browser fail the browser test instead of skipping it
REQUIRE_BROWSER = os.environ.get("KOOPSUMO_REQUIRE_BROWSER") == "1"


@pytest.fixture(scope="module")
def folders(tmp_path_factory) -> dict[str, Path]:
    d = tmp_path_factory.mktemp("report")
    out = {}
    for ctl in ("none", "lti_mpc"):
        sc = load_scenario(
            ROOT / "sumo_scenarios" / "small.yaml",
            ["duration=20", f"controller.type={ctl}", "outputs.fcd=false", "outputs.plots=false"],
        )
        out[ctl] = d / f"small_{ctl}"
        run_scenario(sc, out[ctl], progress=False)
    sc = load_scenario(
        ROOT / "sumo_scenarios" / "bottleneck" / "bottleneck.yaml",
        ["duration=60", "sumo.warmup=10", "outputs.parquet=false"],
    )
    out["net"] = d / "bottleneck"
    run_scenario(sc, out["net"], progress=False)
    spec = {
        "name": "tiny",
        "base": str(ROOT / "sumo_scenarios" / "large.yaml"),
        "set": {"duration": 10, "vehicles.count": 8, "outputs.fcd": False, "outputs.plots": False},
        "cases": [{"label": "none", "controller.type": "none"}, {"label": "lti", "controller.type": "lti_mpc"}],
        "grid": {"vehicles.penetration": [0.0, 0.25], "seed": [1, 2]},
    }
    out["sweep"] = d / "sweep"
    run_sweep(expand_sweep(spec, out=str(out["sweep"]), workers=1), progress=False)
    return out


def _browser(html: Path, *args: str) -> str:
    res = subprocess.run(
        [
            CHROMIUM,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--virtual-time-budget=10000",
            *args,
            html.resolve().as_uri(),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    return res.stdout


def test_report_is_self_contained_and_has_every_section(folders, tmp_path):
    out = tmp_path / "r" / "report.html"
    rc = main(
        [
            str(folders["none"]),
            str(folders["lti_mpc"]),
            str(folders["net"]),
            str(folders["sweep"]),
            "--baseline",
            str(folders["none"]),
            "--out",
            str(out),
        ]
    )
    assert rc == 0
    text = out.read_text()
    assert not re.search(r'(src|href)="(https?:|//|file:)', text) and "<link" not in text  # no external assets
    imgs = re.findall(r'<img alt="([^"]+)" src="data:image/png;base64,', text)
    # time-space, speed std, evolution, edge heat map (runs); curves, time-space, heat map? (sweep)
    assert {
        "time-space diagrams",
        "per-vehicle speed std",
        "speed and gap evolution",
        "edge speeds bottleneck",
        "sweep sweep curves",
        "sweep sweep time-space",
    } <= set(imgs)
    head = pd.read_csv(tmp_path / "r" / "report_headline.csv")
    base = head[head["run"] == "small_none"]
    assert base["delta_pct"].isna().all() and len(base) >= 10
    vs = head[(head["run"] == "small_lti_mpc") & (head["metric"] == "v_std")].iloc[0]
    assert vs["delta_pct"] == pytest.approx((vs["value"] - vs["baseline"]) / vs["baseline"] * 100, abs=0.01)
    assert set(head["metric"]) >= {"net_fuel_g_per_vkm", "net_delay_s_per_km", "net_cav_control_share"}
    sw = pd.read_csv(tmp_path / "r" / "report_sweep_sweep.csv")
    assert set(sw["label"]) == {"none", "lti"} and (sw["n"] == 2).all()
    assert {"v_std_mean", "v_std_std", "v_std_delta_pct", "net_fuel_g_per_vkm_mean"} <= set(sw.columns)
    # paired by seed: each lti run against the mean of the none runs of its own seed
    res = pd.read_csv(folders["sweep"] / "results.csv")
    ref = res[res["label"] == "none"].groupby("seed")["v_std"].mean()
    lti = res[(res["label"] == "lti") & (res["vehicles.penetration"] == 0.25)]
    want = (lti["v_std"].to_numpy() - ref[lti["seed"]].to_numpy()) / ref[lti["seed"]].to_numpy() * 100
    got = sw[(sw["label"] == "lti") & (sw["vehicles.penetration"] == 0.25)].iloc[0]
    assert got["v_std_delta_pct"] == pytest.approx(want.mean(), abs=1e-3)
    assert got["v_std_delta_pct_std"] == pytest.approx(want.std(ddof=1), abs=1e-3)


@pytest.mark.skipif(CHROMIUM is None and not REQUIRE_BROWSER, reason=NO_BROWSER)
def test_every_figure_renders_in_headless_chromium(folders, tmp_path):
    assert CHROMIUM is not None, f"KOOPSUMO_REQUIRE_BROWSER=1 but {NO_BROWSER}"
    out = tmp_path / "report.html"
    assert main([str(folders["none"]), str(folders["net"]), str(folders["sweep"]), "--out", str(out)]) == 0
    n = len(re.findall(r"<img ", out.read_text()))
    dom = _browser(out, "--dump-dom")
    body = re.search(r"<body[^>]*>", dom).group(0)
    assert 'data-figures="ok"' in body, body
    assert f'data-images="{n}"' in body and f'data-decoded="{n}"' in body and n >= 6
    shot = tmp_path / "shot.png"
    _browser(out, f"--screenshot={shot}", "--window-size=1400,3000", "--hide-scrollbars")
    assert shot.is_file() and shot.stat().st_size > 50_000  # a page with figures, not a blank one


@pytest.mark.skipif(CHROMIUM is None, reason=NO_BROWSER)
def test_browser_check_catches_a_broken_figure(tmp_path):
    fig, ax = plt.subplots()
    ax.plot([0, 1])
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    p = tmp_path / "broken.html"
    p.write_text(page("t", [img(buf.getvalue(), "good"), img(b"not a png at all", "broken")]))
    body = re.search(r"<body[^>]*>", _browser(p, "--dump-dom")).group(0)
    assert 'data-figures="broken"' in body and 'data-decoded="1"' in body and 'data-images="2"' in body


def test_bad_input_is_one_line_exit_2(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    for args in ([str(tmp_path / "missing")], [str(tmp_path / "empty")]):
        assert main(args + ["--out", str(tmp_path / "x.html")]) == 2
        err = capsys.readouterr().err.strip()
        assert err.startswith("error: ") and "\n" not in err
    assert not (tmp_path / "x.html").exists()
