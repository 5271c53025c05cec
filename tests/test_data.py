"""Data pipeline: event format, HighD reader, field reader, windows, splits, generator."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from koopsumo.data.events import read_events, validate_events, write_events
from koopsumo.data.field import read_field_csv
from koopsumo.data.highd import read_highd, read_highd_recording
from koopsumo.data.synthetic import synthetic_events
from koopsumo.data.windows import Normalizer, build_windows, split_event_ids, split_windows
from koopsumo.errors import DataError

REALDATA = Path(__file__).resolve().parents[2] / "shared" / "realdata"


# ---- events and windows --------------------------------------------------------------
def test_validate_events_rejects_missing_column() -> None:
    df = synthetic_events(1, 10).drop(columns=["h"])
    with pytest.raises(DataError, match="missing columns"):
        validate_events(df)


def test_events_roundtrip_parquet(tmp_path: Path) -> None:
    ev = synthetic_events(2, 20)
    write_events(ev, tmp_path / "e.parquet")
    back = read_events(tmp_path / "e.parquet")
    pd.testing.assert_frame_equal(ev, back)


def test_windows_shapes_and_slices() -> None:
    ev = synthetic_events(3, 60)
    w = build_windows(ev, P=31, F=15, stride=1)
    assert len(w) == 3 * (60 - 46 + 1)
    assert w.seq.shape == (len(w), 46, 5)
    g = ev[ev.event_id == "syn:0"]
    i = int(np.flatnonzero((w.event == 0) & (w.start == 4))[0])
    T = 4 + 30  # last history step in the event
    np.testing.assert_allclose(w.es()[i, 0], [g.h.iloc[T], g.v.iloc[T], g.v_leader.iloc[T] - g.v.iloc[T]], rtol=1e-6)
    np.testing.assert_allclose(w.v_leader()[i], g.v_leader.iloc[T : T + 15].to_numpy(), rtol=1e-5)
    assert w.history().shape == (len(w), 31, 5)


def test_split_by_event_no_overlap_and_ratio() -> None:
    ids = [f"e{i}" for i in range(100)]
    sp = split_event_ids(ids, seed=3)
    assert not (sp["train"] & sp["val"]) and not (sp["train"] & sp["test"]) and not (sp["val"] & sp["test"])
    assert (len(sp["train"]), len(sp["val"]), len(sp["test"])) == (70, 10, 20)
    assert sp == split_event_ids(list(reversed(ids)), seed=3)  # order-independent, seeded
    w = build_windows(synthetic_events(20, 50), stride=2)
    parts = split_windows(w, split_event_ids(w.event_ids, seed=0))
    seen = [set(np.array(w.event_ids)[p.event]) for p in parts.values()]
    assert not (seen[0] & seen[1]) and not (seen[0] & seen[2]) and not (seen[1] & seen[2])
    assert sum(len(p) for p in parts.values()) == len(w)


def test_normalizer_scale_only_for_es_and_fit_on_train() -> None:
    w = build_windows(synthetic_events(6, 60))
    n = Normalizer.fit(w)
    assert n.es_scale.shape == (3,) and n.vl_scale > 0
    assert n.x_std[4] == 1.0  # constant length feature -> unit std, no division by zero
    n2 = Normalizer.from_dict(n.to_dict())
    np.testing.assert_allclose(n2.x_mean, n.x_mean)
    with pytest.raises(DataError):
        Normalizer.from_dict({"x_mean": [0, 1]})


# ---- HighD ---------------------------------------------------------------------------
def _write_highd(folder: Path, rec: str = "01", dhw_mode: str = "front_to_front") -> dict:
    """Two lanes, both directions; returns the true events {(follower, leader): (frames, gap)}."""
    fps, n = 25, 600  # 24 s
    rows, meta, _truth = [], [], {}
    frames = np.arange(n)
    # direction 2 (x increasing), lane 5: leader 1, follower 2 (gap 20 m -> 25 m), follower 3
    # changes lane after 10 s (so only 10 s < 15 s with the same leader -> no event)
    vehicles = {
        1: (2, 5, 4.5, 1.8, "Car"),
        2: (2, 5, 12.0, 2.5, "Truck"),
        3: (2, 5, 4.0, 1.8, "Car"),
        4: (1, 2, 4.6, 1.8, "Car"),
        5: (1, 2, 4.2, 1.8, "Car"),
    }
    t = frames / fps
    v1 = 25 + np.sin(0.3 * t)
    x_front = {1: 300 + np.cumsum(v1) / fps}
    gap12 = 20 + 5 * t / t[-1]
    x_front[2] = x_front[1] - vehicles[1][2] - gap12
    x_front[3] = x_front[2] - vehicles[2][2] - 30.0
    # direction 1 (x decreasing): leader 4 at smaller x, follower 5 behind (larger x)
    x4 = 900 - 22 * t
    gap45 = 15 + 2 * np.cos(0.2 * t)
    xf = {4: x4, 5: x4 + vehicles[4][2] + gap45}
    for vid, (d, lane, length, width, cls) in vehicles.items():
        for k in frames:
            if d == 2:
                front = x_front[vid][k]
                x, vx = (
                    front - length,
                    (x_front[vid][min(k + 1, n - 1)] - x_front[vid][max(k - 1, 0)]) * fps / (2 if 0 < k < n - 1 else 1),
                )
            else:
                x, vx = xf[vid][k], -22.0
            lane_k = lane if not (vid == 3 and k >= 250) else 4
            prec = {2: 1, 3: 2 if lane_k == 5 else 0, 5: 4}.get(vid, 0)
            if prec:
                gap = (
                    gap12[k] if vid == 2 else (x_front[2][k] - vehicles[2][2] - x_front[3][k]) if vid == 3 else gap45[k]
                )
                dhw = gap + vehicles[prec][2] if dhw_mode == "front_to_front" else gap
            else:
                dhw = 0.0
            rows.append(
                {
                    "frame": k,
                    "id": vid,
                    "x": x,
                    "y": lane * 3.5,
                    "width": length,
                    "height": width,
                    "xVelocity": vx,
                    "yVelocity": 0.0,
                    "xAcceleration": 0.1 if d == 2 else -0.1,
                    "yAcceleration": 0.0,
                    "frontSightDistance": 0,
                    "backSightDistance": 0,
                    "dhw": dhw,
                    "thw": 0,
                    "ttc": 0,
                    "precedingXVelocity": 0,
                    "precedingId": prec,
                    "followingId": 0,
                    "leftPrecedingId": 0,
                    "leftAlongsideId": 0,
                    "leftFollowingId": 0,
                    "rightPrecedingId": 0,
                    "rightAlongsideId": 0,
                    "rightFollowingId": 0,
                    "laneId": lane_k,
                }
            )
        meta.append(
            {
                "id": vid,
                "width": length,
                "height": width,
                "initialFrame": 0,
                "finalFrame": n - 1,
                "numFrames": n,
                "class": cls,
                "drivingDirection": d,
                "traveledDistance": 500,
                "minXVelocity": 20,
                "maxXVelocity": 26,
                "meanXVelocity": 23,
                "minDHW": 10,
                "minTHW": 1,
                "minTTC": 5,
                "numLaneChanges": 1 if vid == 3 else 0,
            }
        )
    pd.DataFrame(rows).to_csv(folder / f"{rec}_tracks.csv", index=False)
    pd.DataFrame(meta).to_csv(folder / f"{rec}_tracksMeta.csv", index=False)
    pd.DataFrame([{"id": int(rec), "frameRate": fps, "locationId": 1, "speedLimit": -1}]).to_csv(
        folder / f"{rec}_recordingMeta.csv", index=False
    )
    return {"gap12": gap12, "gap45": gap45}


@pytest.mark.parametrize("mode", ["front_to_front", "gap"])
def test_highd_recovers_known_events(tmp_path: Path, mode: str) -> None:
    truth = _write_highd(tmp_path, dhw_mode=mode)
    ev, report = read_highd_recording(tmp_path, "01")
    assert report["dhw_convention"] == mode and report["dhw_match_share"] > 0.99
    ids = sorted(ev.event_id.unique())
    assert ids == ["highd:01:2-1:0", "highd:01:5-4:0"]  # vehicle 3 changed lane after 10 s: no event
    e = ev[ev.event_id == "highd:01:2-1:0"]
    assert len(e) == 200  # 600 frames, every 3rd
    np.testing.assert_allclose(np.diff(e.t), 0.12, atol=1e-9)
    np.testing.assert_allclose(e.h.to_numpy(), truth["gap12"][::3], atol=1e-6)
    assert (e.vtype == "truck").all() and (e.leader_vtype == "car").all()
    np.testing.assert_allclose(e.length, 12.0)
    e2 = ev[ev.event_id == "highd:01:5-4:0"]
    np.testing.assert_allclose(e2.h.to_numpy(), truth["gap45"][::3], atol=1e-6)
    np.testing.assert_allclose(e2.v, 22.0)
    assert (e2.a > 0).all()  # x decreasing: xAcceleration -0.1 is +0.1 along the motion
    assert len(read_highd(tmp_path)) == len(ev)


def test_highd_wrong_geometry_raises(tmp_path: Path) -> None:
    _write_highd(tmp_path)
    tr = pd.read_csv(tmp_path / "01_tracks.csv")
    tr["x"] = tr["x"] + np.where(tr["id"] == 2, 7.0, 0.0)  # boxes no longer agree with dhw
    tr.to_csv(tmp_path / "01_tracks.csv", index=False)
    with pytest.raises(DataError, match="dhw"):
        read_highd_recording(tmp_path, "01")


def test_highd_missing_files(tmp_path: Path) -> None:
    with pytest.raises(DataError):
        read_highd(tmp_path)


# ---- field data ----------------------------------------------------------------------
def _field_csv(path: Path) -> None:
    t = np.round(np.arange(0, 30, 0.1), 3)
    rows = []
    for pid, gap0 in (("good", 15.0), ("neg", 10.0)):
        gap = gap0 + np.sin(t)
        if pid == "neg":
            gap[100] = -1.0
        keep = np.ones(len(t), bool)
        if pid == "good":
            keep[150:160] = False  # a 1 s drop-out
        for k in np.flatnonzero(keep):
            rows.append(
                {
                    "pair_id": pid,
                    "t": t[k],
                    "follower_speed": 10.0,
                    "follower_accel": 0.0,
                    "gap": gap[k],
                    "leader_speed": 10.5,
                    "follower_length": "",
                    "leader_length": "",
                }
            )
    pd.DataFrame(rows).to_csv(path, index=False)


def test_field_reader_cleaning(tmp_path: Path) -> None:
    _field_csv(tmp_path / "f.csv")
    ev = read_field_csv(tmp_path / "f.csv", min_duration_s=5.0)
    assert set(ev.event_id) == {"field:good:0", "field:good:1"}  # 'neg' dropped, drop-out splits
    for _, g in ev.groupby("event_id"):
        np.testing.assert_allclose(np.diff(g.t), 0.12, atol=1e-9)
    assert (ev.length == 4.6).all() and (ev.vtype == "car").all()


@pytest.mark.skipif(not (REALDATA / "openacc_zalazone_human").is_dir(), reason="shared realdata not present")
def test_field_reader_on_real_openacc_slice() -> None:
    ev = read_field_csv(REALDATA / "openacc_zalazone_human" / "openacc_zalazone_human.csv", max_rows=20000)
    assert ev.event_id.nunique() >= 3
    assert (ev.h > 0.5).all() and (ev.h < 80).all()
    for _, g in ev.groupby("event_id"):
        np.testing.assert_allclose(np.diff(g.t), 0.12, atol=1e-9)
        assert len(g) * 0.12 >= 10.0 - 0.12
    w = build_windows(ev)
    assert len(w) > 0 and np.isfinite(w.seq).all()


# ---- SUMO generator --------------------------------------------------------------------
def test_sumo_generator_tiny_run(tmp_path: Path) -> None:
    pytest.importorskip("libsumo")
    from koopsumo.sim.generator import GeneratorConfig, generate, scenario_dict

    cfg = GeneratorConfig(
        seed=1, n_scenarios=1, duration=12.0, vehicles_per_scenario=3, out=str(tmp_path / "ev.parquet")
    )
    assert scenario_dict(cfg, 0) == scenario_dict(cfg, 0)
    assert scenario_dict(cfg, 0) != scenario_dict(cfg, 1)
    ev = read_events(generate(cfg))
    assert ev.event_id.nunique() == 3
    assert len(ev) == 3 * 100
    assert (ev.h > 0).all()
    g = ev[ev.event_id == ev.event_id.iloc[0]]
    np.testing.assert_allclose(np.diff(g.t), 0.12, atol=1e-6)
