"""network_metrics against a hand-built tripinfo: every total derived by hand below."""

from __future__ import annotations

import math

import pandas as pd
import pytest

from koopsumo.netmetrics import TRIPINFO, summarise

#: id, vType, depart, arrival, duration, routeLength, timeLoss, waitingCount, fuel_abs [mg], CO2_abs [mg]
TRIPS = [
    ("h", "car", 0, 300, 300, 6000, 5, 0, 100000, 300000),  # the head: never counted
    ("a", "car", 12, 212, 200, 4000, 20, 2, 200000, 600000),
    ("b", "cav", 20, 320, 300, 5000, 40, 1, 300000, 900000),
    ("c", "truck", 30, -1, 340, 3000, 100, 3, 500000, 1500000),  # still driving at the end
    ("d", "car", 5, 105, 100, 2000, 10, 0, 100000, 300000),  # departed before the window
]


def tripinfo_xml() -> str:
    rows = [
        f'<tripinfo id="{i}" vType="{vt}" depart="{d}" arrival="{a}" duration="{du}" routeLength="{rl}" '
        f'timeLoss="{tl}" waitingCount="{wc}" waitingTime="0" departDelay="0">'
        f'<emissions fuel_abs="{f}" CO2_abs="{co2}"/></tripinfo>'
        for i, vt, d, a, du, rl, tl, wc, f, co2 in TRIPS
    ]
    return "<tripinfos>" + "".join(rows) + "</tripinfos>"


def traj() -> pd.DataFrame:
    rows = [(t, "h", "head", "car", 0) for t in (10, 11)]
    rows += [(t, "a", "hdv", "car", 0) for t in (12, 13)] + [(t, "c", "hdv", "truck", 0) for t in (30, 31)]
    rows += [(9, "b", "cav", "car", 0)] + [(t, "b", "cav", "car", c) for t, c in ((20, 1), (21, 1), (22, 0), (23, 1))]
    rows += [(5, "d", "hdv", "car", 0)]
    return pd.DataFrame(rows, columns=["t", "id", "role", "type", "controlled"])


def test_totals_by_hand(tmp_path):
    (tmp_path / TRIPINFO).write_text(tripinfo_xml())
    s = summarise(tmp_path, traj(), since=10.0, end=370.0)
    t = s["totals"]
    # in the window (departed at or after 10 s, not the head): a, b, c
    assert t["vehicles"] == 3 and t["finished"] == 2
    assert t["travel_time_mean_s"] == pytest.approx((200 + 300) / 2)  # finished trips only
    assert t["delay_mean_s"] == pytest.approx((20 + 40) / 2)
    assert t["stops_mean"] == pytest.approx((2 + 1 + 3) / 3)
    assert t["vkt_km"] == pytest.approx(12.0)  # 4 + 5 + 3 km
    assert t["delay_s_per_km"] == pytest.approx(160 / 12)
    assert t["stops_per_km"] == pytest.approx(6 / 12)
    assert t["trip_speed_m_s"] == pytest.approx(12000 / 840)
    assert t["fuel_g_per_vkm"] == pytest.approx(1000 / 12)
    assert t["fuel_l_per_100km"] == pytest.approx(1000 / 745 * 100 / 12)
    assert t["co2_g_per_vkm"] == pytest.approx(3000 / 12)
    # arrivals at or after 10 s of every vehicle but the head: a, b, d; over 360 s = 0.1 h
    assert t["arrived"] == 3 and t["throughput_veh_h"] == pytest.approx(30.0)
    assert t["cav_control_share"] == pytest.approx(0.75)  # b: 3 of its 4 steps from 10 s
    assert s["by_role"]["hdv"]["vehicles"] == 2 and s["by_role"]["hdv"]["finished"] == 1
    assert s["by_role"]["cav"]["travel_time_mean_s"] == pytest.approx(300.0)
    assert s["by_vtype"]["truck"]["finished"] == 0 and s["by_vtype"]["truck"]["travel_time_mean_s"] is None
    veh = s["_tables"]["network_vehicles.csv"].set_index("id")
    assert veh.loc["a", "fuel_g_per_km"] == pytest.approx(200 / 4) and veh.loc["b", "control_share"] == 0.75
    assert math.isnan(veh.loc["c", "arrival"]) and veh.loc["c", "finished"] == 0


def test_window_from_zero_counts_every_departure(tmp_path):
    (tmp_path / TRIPINFO).write_text(tripinfo_xml())
    t = summarise(tmp_path, traj(), since=0.0, end=360.0)["totals"]
    assert t["vehicles"] == 4 and t["finished"] == 3  # a, b, c, d
    assert t["arrived"] == 3 and t["throughput_veh_h"] == pytest.approx(30.0)  # 3 in 0.1 h
    assert t["vkt_km"] == pytest.approx(14.0)


def test_truncated_tripinfo_is_noted(tmp_path):
    (tmp_path / TRIPINFO).write_text(tripinfo_xml()[:-40])
    s = summarise(tmp_path, traj(), since=10.0, end=370.0)
    assert any("truncated" in n for n in s["notes"])


def edge(eid: str, **kv) -> str:
    return f'<edge id="{eid}" ' + " ".join(f'{k}="{v}"' for k, v in kv.items()) + "/>"


EDGES = (
    '<meandata><interval begin="0" end="10">'
    + edge("e", sampledSeconds=50, density=99, speed=99, traveltime=1, entered=100)
    + '</interval><interval begin="10" end="40">'
    + edge("e", sampledSeconds=100, density=10, speed=20, traveltime=50, entered=5, occupancy=1)
    + edge("f", sampledSeconds=0, density=0, entered=0)
    + '</interval><interval begin="40" end="100">'
    + edge("e", sampledSeconds=300, density=20, speed=10, traveltime=100, entered=7, occupancy=4)
    + "</interval></meandata>"
)


def test_edges_by_hand(tmp_path):
    from koopsumo.netmetrics import EDGEDATA

    (tmp_path / TRIPINFO).write_text(tripinfo_xml())
    (tmp_path / EDGEDATA).write_text(EDGES)
    s = summarise(tmp_path, traj(), since=10.0, end=100.0)
    e = s["_tables"]["network_edges.csv"].set_index("edge")
    # the interval before 10 s is left out; density by interval length (30 s, 60 s)
    assert e.loc["e", "density_veh_km"] == pytest.approx((10 * 30 + 20 * 60) / 90)
    assert e.loc["e", "occupancy_pct"] == pytest.approx((1 * 30 + 4 * 60) / 90)
    assert e.loc["e", "speed_m_s"] == pytest.approx((20 * 100 + 10 * 300) / 400)  # by sampled seconds
    assert e.loc["e", "entered"] == 12 and e.loc["e", "sampled_s"] == 400
    # length = traveltime x speed = 1000 m in both intervals; over the window's 12.5 m/s: 80 s
    assert e.loc["e", "traveltime_s"] == pytest.approx(80.0)
    assert (e.loc["e", "begin"], e.loc["e", "end"]) == (10.0, 100.0)
    assert math.isnan(e.loc["f", "speed_m_s"]) and math.isnan(e.loc["f", "traveltime_s"])
    assert s["edges"]["n"] == 2 and s["edges"]["speed_mean_m_s"] == pytest.approx(12.5)
    assert s["edges"]["density_mean_veh_km"] == pytest.approx(e.loc["e", "density_veh_km"])  # f weighs 0
    assert s["edge_period_s"] == pytest.approx(30.0)  # median of 10, 30, 60
    assert len(s["_tables"]["network_edges_t.csv"]) == 4 and s["notes"] == []


def test_missing_outputs_are_notes_and_written_as_null(tmp_path):
    import json

    from koopsumo.netmetrics import write_network_metrics

    h = write_network_metrics(tmp_path, traj(), 10.0, 100.0)
    doc = json.loads((tmp_path / "network_metrics.json").read_text())
    assert doc["notes"] == ["no tripinfo output (tripinfo.xml)", "no edgeData output (edgedata.xml)"]
    assert h["net_vehicles"] == 0 and h["net_travel_time_mean_s"] is None and h["net_edge_speed_mean_m_s"] is None
    assert h["net_cav_control_share"] == pytest.approx(0.75) and "_tables" not in doc
    for name in ("network_vehicles.csv", "network_edges.csv", "network_edges_t.csv"):
        assert (tmp_path / name).is_file()


def test_options_and_period(tmp_path):
    from koopsumo.netmetrics import ADDITIONAL, EDGEDATA, config_tripinfo, edge_period, sumo_output_options

    assert [edge_period(d) for d in (10, 100, 210, 600, 2000)] == [5.0, 5.0, 10.0, 30.0, 60.0]
    assert config_tripinfo(tmp_path) is None
    opts = sumo_output_options(tmp_path, 0.0, 600.0, additional=["/x/a.add.xml"])
    add = (tmp_path / ADDITIONAL).read_text()
    assert f'file="{EDGEDATA}" period="30"' in add and 'excludeEmpty="true"' in add
    assert opts[:2] == ["--tripinfo-output", str(tmp_path.resolve() / TRIPINFO)]
    assert opts[opts.index("--additional-files") + 1] == f"/x/a.add.xml,{tmp_path.resolve() / ADDITIONAL}"
    assert opts[opts.index("--device.emissions.probability") + 1] == "1"
    assert 'period="7"' in ((sumo_output_options(tmp_path, 0, 10, period=7.0)), (tmp_path / ADDITIONAL).read_text())[1]
    (tmp_path / "run.sumocfg").write_text(
        '<configuration><output><tripinfo-output value="mine.xml, other.xml"/></output></configuration>'
    )
    assert config_tripinfo(tmp_path) == "mine.xml"
    assert sumo_output_options(tmp_path, 0, 10)[1].endswith("mine.xml")
    (tmp_path / "run.sumocfg").write_text("<configuration><output>")
    assert config_tripinfo(tmp_path) is None


def test_tripinfo_fields_edges_of_the_arrival_and_missing_attributes(tmp_path):
    from koopsumo.netmetrics import TRIP_COLUMNS, read_tripinfo

    p = tmp_path / "t.xml"
    p.write_text(
        "<tripinfos>"
        '<tripinfo id="z" vType="car" depart="0" arrival="0" duration="0" routeLength="0" timeLoss="0"'
        ' waitingCount="0" waitingTime="4.5" departDelay="1.25"><emissions fuel_abs="7" CO2_abs="9"/></tripinfo>'
        '<tripinfo depart="3" arrival="0.5"/>'  # no id, no vType, no emissions
        "</tripinfos>"
    )
    df, complete = read_tripinfo(p)
    assert complete and list(df.columns) == TRIP_COLUMNS
    z, bare = df.iloc[0], df.iloc[1]
    assert z["arrival"] == 0.0 and z["finished"] == 1  # arriving at t = 0 is arriving
    assert bare["arrival"] == 0.5 and bare["finished"] == 1
    assert (z["waiting_time_s"], z["depart_delay_s"], z["fuel_mg"], z["co2_mg"]) == (4.5, 1.25, 7.0, 9.0)
    assert (bare["id"], bare["vtype"]) == ("", "") and math.isnan(bare["fuel_mg"]) and math.isnan(bare["co2_mg"])
    assert math.isnan(bare["travel_time_s"])
    (tmp_path / "e.xml").write_text("<tripinfos></tripinfos>")
    empty, _ = read_tripinfo(tmp_path / "e.xml")
    assert len(empty) == 0 and list(empty.columns) == TRIP_COLUMNS


def test_edgedata_columns_and_an_edge_without_id(tmp_path):
    from koopsumo.netmetrics import EDGE_FIELDS, read_edgedata

    (tmp_path / "e.xml").write_text('<meandata><interval begin="0" end="5"><edge speed="3"/></interval></meandata>')
    df, complete = read_edgedata(tmp_path / "e.xml")
    assert complete and list(df.columns) == ["begin", "end", "edge", *EDGE_FIELDS.values()]
    assert df["edge"].iloc[0] == "" and df["speed_m_s"].iloc[0] == 3.0 and math.isnan(df["density_veh_km"].iloc[0])
    (tmp_path / "n.xml").write_text("<meandata></meandata>")
    assert list(read_edgedata(tmp_path / "n.xml")[0].columns) == list(df.columns)


def test_vehicles_without_trajectories_are_unknown(tmp_path):
    (tmp_path / TRIPINFO).write_text(tripinfo_xml())
    for empty in (None, pd.DataFrame(columns=["t", "id", "role", "type"])):
        s = summarise(tmp_path, empty, since=0.0, end=360.0)
        veh = s["_tables"]["network_vehicles.csv"]
        assert set(veh["role"]) == {"unknown"} and set(veh["class"]) == {"unknown"}
        assert s["totals"]["vehicles"] == 5 and s["totals"]["cav_control_share"] is None  # the head too: no roles


def test_everything_exactly_at_the_window_start_counts(tmp_path):
    """since = 10: a departure, an arrival, a CAV step and an edge interval at exactly 10 s
    count; 1 s earlier they do not."""
    trips = (
        '<tripinfos><tripinfo id="p" vType="car" depart="10" arrival="10" duration="0" routeLength="0"'
        ' timeLoss="0" waitingCount="0"><emissions fuel_abs="5" CO2_abs="8"/></tripinfo>'
        '<tripinfo id="q" vType="car" depart="9" arrival="9.5" duration="0.5" routeLength="10" timeLoss="0"'
        ' waitingCount="0"/>'
        '<tripinfo id="r" vType="cav" depart="10.5" arrival="-1" duration="50" routeLength="1500" timeLoss="3"'
        ' waitingCount="1"><emissions fuel_abs="1500000" CO2_abs="4500000"/></tripinfo></tripinfos>'
    )
    (tmp_path / TRIPINFO).write_text(trips)
    from koopsumo.netmetrics import EDGEDATA

    (tmp_path / EDGEDATA).write_text(
        '<meandata><interval begin="9" end="10">'
        + edge("e", sampledSeconds=7, density=50, speed=1, entered=9)
        + '</interval><interval begin="10" end="20">'
        + edge("e", sampledSeconds=0, density=5, entered=2)
        + "</interval></meandata>"
    )
    tr = pd.DataFrame(
        [(10.0, "r", "cav", "car"), (9.0, "r", "cav", "car"), (11.0, "r", "cav", "car")],
        columns=["t", "id", "role", "type"],
    )
    tr["applied"] = [20.0, 20.0, None]  # the generated road's form: a command was applied
    s = summarise(tmp_path, tr, since=10.0, end=46.0)
    t = s["totals"]
    assert t["vehicles"] == 2 and t["finished"] == 1  # p (departs at 10) and r; not q
    assert t["arrived"] == 1 and t["throughput_veh_h"] == pytest.approx(1 / 0.01)  # p, over 36 s
    assert t["cav_control_share"] == pytest.approx(0.5)  # r at 10 s (applied) and 11 s (not)
    assert t["co2_g_per_vkm"] == pytest.approx(4500.008 / 1.5) and t["delay_s_per_km"] == pytest.approx(2.0)
    veh = s["_tables"]["network_vehicles.csv"].set_index("id")
    assert math.isnan(veh.loc["p", "fuel_g_per_km"]) and math.isnan(veh.loc["p", "co2_g_per_km"])  # 0 km
    assert veh.loc["r", "co2_g_per_km"] == pytest.approx(3000.0) and veh.loc["r", "fuel_g_per_km"] == 1000.0
    assert (veh.loc["p", "role"], veh.loc["p", "class"], veh.loc["r", "class"]) == ("unknown", "unknown", "car")
    assert list(s["by_vtype"]) == ["car", "cav"] and list(s["by_role"]) == ["cav", "unknown"]  # sorted
    e = s["_tables"]["network_edges.csv"].iloc[0]
    assert e["density_veh_km"] == pytest.approx(5.0) and e["entered"] == 2  # the interval at 10 s only
    assert math.isnan(e["speed_m_s"])  # no sampled second in the window


def test_ratio_and_mean_edges():
    from koopsumo.netmetrics.summary import _mean, _ratio

    assert _ratio(3.0, 2.0) == 1.5 and _ratio(3.0, 0.0) is None and _ratio(3.0, -2.0) is None
    assert _ratio(math.nan, 2.0) is None and _ratio(3.0, math.inf) is None
    assert _mean(pd.Series(["1", "x", 3.0])) == pytest.approx(2.0) and _mean(pd.Series([], dtype=float)) is None
