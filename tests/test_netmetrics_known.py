"""Network metrics (koopsumo/netmetrics/) at their edges, by hand: the SUMO options and
the additional file word for word, the tables' columns without SUMO output, classes and
vClasses, control shares without control columns, sub-kilometre trips, short intervals
and few sampled seconds in the edge averages, and the files as written. SUMO's
tripinfo and edgeData are hand-built in the form SUMO writes them."""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from test_netmetrics_hand import edge, traj, tripinfo_xml

from koopsumo.netmetrics import (
    ADDITIONAL,
    EDGE_FIELDS,
    EDGEDATA,
    TRIPINFO,
    config_tripinfo,
    control_share,
    summarise,
    sumo_output_options,
    write_network_metrics,
)
from koopsumo.netmetrics.summary import _finite, _json_default

EDGE_COLUMNS = ["begin", "end", "edge", *EDGE_FIELDS.values()]


def test_sumo_options_and_the_additional_file_word_for_word(tmp_path: Path) -> None:
    """A window 100..700 s: 600 s / 20 = 30 s intervals."""
    opts = sumo_output_options(tmp_path, 100.0, 700.0)
    folder = tmp_path.resolve()
    assert opts == [
        "--tripinfo-output",
        str(folder / TRIPINFO),
        "--tripinfo-output.write-unfinished",
        "true",
        "--device.emissions.probability",
        "1",
        "--additional-files",
        str(folder / ADDITIONAL),
    ]
    root = ET.parse(tmp_path / ADDITIONAL).getroot()
    assert root.tag == "additional" and [c.tag for c in root] == ["edgeData"]
    assert root[0].attrib == {"id": "koopsumo_netm", "file": EDGEDATA, "period": "30", "excludeEmpty": "true"}


def test_the_tripinfo_file_of_a_full_sumocfg(tmp_path: Path) -> None:
    """Other options with a value come before the output section: only tripinfo-output counts."""
    (tmp_path / "run.sumocfg").write_text(
        '<configuration><input><net-file value="net.net.xml"/><route-files value="r.rou.xml"/></input>'
        '<output><tripinfo-output value="trips.xml"/></output></configuration>'
    )
    assert config_tripinfo(tmp_path) == "trips.xml"


def test_without_edge_data_the_tables_keep_their_columns(tmp_path: Path) -> None:
    (tmp_path / TRIPINFO).write_text(tripinfo_xml())
    s = summarise(tmp_path, traj(), since=10.0, end=370.0)
    assert list(s["_tables"]["network_edges_t.csv"].columns) == EDGE_COLUMNS
    assert list(s["_tables"]["network_edges.csv"].columns) == EDGE_COLUMNS
    assert s["edge_period_s"] is None
    assert s["edges"] == {"n": 0, "speed_mean_m_s": None, "density_mean_veh_km": None, "flow_mean_veh_h": None}
    assert (s["since_s"], s["end_s"], s["tripinfo"]) == (10.0, 370.0, "tripinfo.xml")
    # by model class (the trajectories' type): in the window a and b are cars, c a truck
    assert set(s["by_class"]) == {"car", "truck"}
    assert (s["by_class"]["car"]["vehicles"], s["by_class"]["car"]["finished"]) == (2, 2)
    assert (s["by_class"]["truck"]["vehicles"], s["by_class"]["truck"]["finished"]) == (1, 0)


def test_vclass_comes_from_the_trajectories(tmp_path: Path) -> None:
    (tmp_path / TRIPINFO).write_text(tripinfo_xml())
    tr = traj()
    tr["vclass"] = tr["type"].map({"car": "passenger", "truck": "truck"})
    veh = summarise(tmp_path, tr, since=0.0, end=360.0)["_tables"]["network_vehicles.csv"].set_index("id")
    assert veh.loc["a", "vclass"] == "passenger" and veh.loc["c", "vclass"] == "truck"


def test_control_share_without_roles_or_control_columns() -> None:
    no_roles = pd.DataFrame({"t": [1.0, 2.0], "id": ["x", "x"]})
    share, per = control_share(no_roles, 0.0)
    assert share is None and len(per) == 0 and per.dtype == float
    share, per = control_share(None, 0.0)
    assert share is None and per.dtype == float
    hdv_only = pd.DataFrame({"t": [1.0], "id": ["x"], "role": ["hdv"]})
    assert control_share(hdv_only, 0.0)[1].dtype == float
    # CAV steps but neither 'controlled' nor 'applied': none was under control
    plain = pd.DataFrame({"t": [1.0, 2.0, 2.0], "id": ["x", "x", "y"], "role": ["cav", "cav", "cav"]})
    share, per = control_share(plain, 0.0)
    assert share == 0.0 and per.to_dict() == {"x": 0.0, "y": 0.0}


def test_a_trip_under_a_kilometre_has_its_per_km_figures(tmp_path: Path) -> None:
    """500 m, 100 000 mg fuel, 300 000 mg CO2: 100 g / 0.5 km = 200 g/km, 600 g/km."""
    (tmp_path / TRIPINFO).write_text(
        '<tripinfos><tripinfo id="s" vType="car" depart="1" arrival="40" duration="39" routeLength="500"'
        ' timeLoss="2" waitingCount="0"><emissions fuel_abs="100000" CO2_abs="300000"/></tripinfo></tripinfos>'
    )
    veh = summarise(tmp_path, None, since=0.0, end=60.0)["_tables"]["network_vehicles.csv"].iloc[0]
    assert veh["fuel_g_per_km"] == pytest.approx(200.0) and veh["co2_g_per_km"] == pytest.approx(600.0)


def test_a_warmup_under_a_second_still_filters_departures(tmp_path: Path) -> None:
    """since 0.5: the vehicle departing at 0.2 s is before the window, the one at 0.6 s in it."""
    trips = "".join(
        f'<tripinfo id="{i}" vType="car" depart="{d}" arrival="50" duration="40" routeLength="800"'
        ' timeLoss="1" waitingCount="0"/>'
        for i, d in (("early", 0.2), ("late", 0.6))
    )
    (tmp_path / TRIPINFO).write_text(f"<tripinfos>{trips}</tripinfos>")
    assert summarise(tmp_path, None, since=0.5, end=60.0)["totals"]["vehicles"] == 1


#: intervals A 100-160 s, B 160-190 s and the run's last, C 190-190.5 s (the run ends
#: between two periods); edge e in all three (no occupancy written in B), edge b only in
#: A with 0.5 sampled seconds of a crawling vehicle (0.4 m/s); SUMO lists e before b
EDGES = (
    '<meandata><interval begin="100" end="160">'
    + edge("e", sampledSeconds=120, density=10, occupancy=4, speed=10, traveltime=100, entered=3)
    + edge("b", sampledSeconds=0.5, density=1, occupancy=1, speed=0.4, traveltime=2500, entered=1)
    + '</interval><interval begin="160" end="190">'
    + edge("e", sampledSeconds=60, density=20, speed=5, traveltime=200, entered=2)
    + '</interval><interval begin="190" end="190.5">'
    + edge("e", sampledSeconds=0.8, density=8, occupancy=2, speed=4, traveltime=250, flow=36, entered=1)
    + "</interval></meandata>"
)


def _edges(tmp_path: Path, since: float) -> tuple[pd.DataFrame, dict]:
    (tmp_path / EDGEDATA).write_text(EDGES)
    s = summarise(tmp_path, None, since=since, end=190.5)
    return s["_tables"]["network_edges.csv"].set_index("edge"), s


def test_edge_averages_with_a_short_last_interval(tmp_path: Path) -> None:
    """From 160 s: B (30 s) and C (0.5 s). density (20 x 30 + 8 x 0.5) / 30.5 = 19.80328;
    occupancy, not written in B (0 there): (0 x 30 + 2 x 0.5) / 30.5 = 0.032787; speed by
    sampled seconds (5 x 60 + 4 x 0.8) / 60.8 = 4.986842; entered 2 + 1."""
    e, _ = _edges(tmp_path, 160.0)
    assert list(e.index) == ["e"]
    assert e.loc["e", "density_veh_km"] == pytest.approx(604.0 / 30.5)
    assert e.loc["e", "occupancy_pct"] == pytest.approx(1.0 / 30.5)
    assert e.loc["e", "speed_m_s"] == pytest.approx(303.2 / 60.8)
    assert e.loc["e", "entered"] == 3.0


def test_the_last_half_second_alone(tmp_path: Path) -> None:
    """From 190 s: only C, 0.5 s long with 0.8 sampled seconds: density 8, speed 4, flow 36,
    and the network's edge speed 4 (a mean over 0.8 sampled seconds)."""
    e, s = _edges(tmp_path, 190.0)
    assert (e.loc["e", "density_veh_km"], e.loc["e", "speed_m_s"], e.loc["e", "flow_veh_h"]) == (8.0, 4.0, 36.0)
    assert s["edges"]["speed_mean_m_s"] == pytest.approx(4.0)
    assert s["edges"]["flow_mean_veh_h"] == pytest.approx(36.0)


def test_a_crawling_vehicle_counts_in_speed_and_travel_time(tmp_path: Path) -> None:
    """Edge b from 100 s: 0.5 sampled seconds at 0.4 m/s: speed 0.4; length 2500 x 0.4 =
    1000 m, over 0.4 m/s: 2500 s."""
    e, s = _edges(tmp_path, 100.0)
    assert e.loc["b", "speed_m_s"] == pytest.approx(0.4)
    assert e.loc["b", "traveltime_s"] == pytest.approx(2500.0)
    assert list(e.index) == ["e", "b"]  # in the order SUMO lists them, not sorted
    assert list(s["_tables"]["network_edges.csv"].columns) == EDGE_COLUMNS  # traveltime_s in its place


def test_truncated_edge_data_is_noted(tmp_path: Path) -> None:
    (tmp_path / TRIPINFO).write_text(tripinfo_xml())
    (tmp_path / EDGEDATA).write_text(EDGES[:-40])
    s = summarise(tmp_path, None, since=100.0, end=190.5)
    assert s["notes"] == ["edgedata.xml is truncated: intervals after the break are missing"]


def test_files_as_written(tmp_path: Path) -> None:
    """The CSVs without an index column, numbers to 6 significant digits (3000 m and 1000 mg
    of fuel: 1/3 g/km = 0.333333); the JSON indented by two spaces; the headline's edge speed."""
    (tmp_path / TRIPINFO).write_text(
        '<tripinfos><tripinfo id="t" vType="car" depart="0" arrival="100" duration="100" routeLength="3000"'
        ' timeLoss="1" waitingCount="0"><emissions fuel_abs="1000" CO2_abs="3000"/></tripinfo></tripinfos>'
    )
    (tmp_path / EDGEDATA).write_text(EDGES)
    h = write_network_metrics(tmp_path, None, 190.0, 190.5)
    assert h["net_edge_speed_mean_m_s"] == pytest.approx(4.0)
    text = (tmp_path / "network_vehicles.csv").read_text()
    header, row = text.splitlines()[:2]
    assert header.startswith("id,vtype,depart,") and row.startswith("t,car,0")
    assert ",0.333333," in row
    doc = (tmp_path / "network_metrics.json").read_text()
    assert doc.startswith('{\n  "since_s": 190.0,\n  "end_s": 190.5,\n')
    assert json.loads(doc)["edges"]["speed_mean_m_s"] == pytest.approx(4.0)
    assert not list(tmp_path.glob(".*.tmp"))


def test_non_finite_numbers_become_null() -> None:
    got = _finite({"a": [math.nan, 1.5, np.float64(math.inf)], "b": (np.float32(2.0), "x"), "c": {"d": -math.inf}})
    assert got == {"a": [None, 1.5, None], "b": [2.0, "x"], "c": {"d": None}}


def test_numpy_scalars_in_json() -> None:
    """The JSON fallback: numpy integers as ints, numpy floats as floats (non-finite: null),
    anything else as its text."""
    assert _json_default(np.int64(3)) == 3 and type(_json_default(np.int64(3))) is int
    assert _json_default(np.float32(0.5)) == 0.5 and type(_json_default(np.float32(0.5))) is float
    assert _json_default(np.float64(math.nan)) is None
    assert _json_default(Path("a/b")) == "a/b"
    assert json.loads(json.dumps({"n": np.int64(2), "p": Path("x")}, default=_json_default)) == {"n": 2, "p": "x"}


def test_a_standstill_edge_has_no_travel_time(tmp_path: Path) -> None:
    """A vehicle stopped on edge ab from 10 to 30 s, as SUMO 1.x writes it (a real run's
    edgeData, trimmed): speed 0, traveltime 100000 in the first stopped interval and none
    in the next. Length 100000 x 0 = 0 m over a speed of 0: no travel time (not 0 / 0)."""
    stopped = (
        'sampledSeconds="10.00" density="3.33" laneDensity="3.33" occupancy="1.67" waitingTime="0.00" '
        'timeLoss="0.00" speed="0.00" speedRelative="0.00" entered="0" left="0" flow="0.00" distance="0.00"'
    )
    (tmp_path / EDGEDATA).write_text(
        f'<meandata><interval begin="10.00" end="20.00" id="d"><edge id="ab" traveltime="100000.00" {stopped}/>'
        f'</interval><interval begin="20.00" end="30.00" id="d"><edge id="ab" {stopped}/></interval></meandata>'
    )
    e = summarise(tmp_path, None, since=10.0, end=30.0)["_tables"]["network_edges.csv"].iloc[0]
    assert e["speed_m_s"] == 0.0 and e["sampled_s"] == 20.0 and math.isnan(e["traveltime_s"])
    assert e["density_veh_km"] == pytest.approx(3.33)
