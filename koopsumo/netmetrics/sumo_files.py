"""SUMO's output files for the network metrics: the options that make SUMO write them,
and their parsing (tripinfo, edgeData) into tables; see :mod:`koopsumo.netmetrics`."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import pandas as pd

TRIPINFO = "tripinfo.xml"
EDGEDATA = "edgedata.xml"
ADDITIONAL = "netm.add.xml"
#: gasoline density turning SUMO's fuel mass into litres [g/l] (as metrics.json's fuel_l)
FUEL_DENSITY_G_PER_L = 745.0


def edge_period(duration: float) -> float:
    """Interval of the per-edge time series [s]: about 20 intervals, 5-60 s, whole seconds."""
    return float(min(60.0, max(5.0, round(duration / 20.0))))


def config_tripinfo(folder: Path) -> str | None:
    """The tripinfo file name a ``run.sumocfg`` in ``folder`` already asks for, or None."""
    cfg = Path(folder) / "run.sumocfg"
    if not cfg.is_file():
        return None
    try:
        root = ET.parse(cfg).getroot()
    except ET.ParseError:
        return None
    for el in root.iter("tripinfo-output"):
        if el.attrib.get("value"):
            return Path(el.attrib["value"].split(",")[0].strip()).name
    return None


def sumo_output_options(
    folder: Path, since: float, end: float, additional: list[str] | None = None, period: float | None = None
) -> list[str]:
    """SUMO options (one token each) for the network metrics; writes ``folder/netm.add.xml``.

    Args:
        folder: the run folder; SUMO writes its outputs here (absolute paths).
        since: start of the measured window [s] (begin + warmup); sets the default period.
        end: end of the simulation [s].
        additional: the run's other additional files (absolute paths): the option
            ``--additional-files`` replaces the config's list, so they are named again.
        period: edge time-series interval [s] (default :func:`edge_period`).
    """
    folder = Path(folder).resolve()
    period = float(period) if period else edge_period(end - since)
    (folder / ADDITIONAL).write_text(
        "<additional>\n"
        f'    <edgeData id="koopsumo_netm" file="{EDGEDATA}" period="{period:g}" excludeEmpty="true"/>\n'
        "</additional>\n"
    )
    tripinfo = config_tripinfo(folder) or TRIPINFO
    return [
        "--tripinfo-output",
        str(folder / tripinfo),
        "--tripinfo-output.write-unfinished",
        "true",
        "--device.emissions.probability",
        "1",
        "--additional-files",
        ",".join([*(additional or []), str(folder / ADDITIONAL)]),
    ]


# ---- parsing ------------------------------------------------------------------------
def _iter_elements(path: Path, tag: str) -> tuple[list[ET.Element], bool]:
    """Elements ``tag`` of an XML file; (elements, complete) — a truncated file gives
    what was read before the break and ``complete = False``."""
    out: list[ET.Element] = []
    try:
        for _, el in ET.iterparse(path, events=("end",)):
            if el.tag == tag:
                out.append(el)
    except ET.ParseError:
        return out, False
    return out, True


def _f(el: ET.Element, key: str) -> float:
    try:
        return float(el.attrib[key])
    except (KeyError, ValueError):
        return math.nan


TRIP_COLUMNS = [
    "id",
    "vtype",
    "depart",
    "arrival",
    "finished",
    "travel_time_s",
    "route_length_m",
    "time_loss_s",
    "waiting_time_s",
    "stops",
    "depart_delay_s",
    "fuel_mg",
    "co2_mg",
]


def read_tripinfo(path: Path) -> tuple[pd.DataFrame, bool]:
    """Per vehicle: SUMO's tripinfo attributes and emissions [s, m, mg]; (table, complete)."""
    rows = []
    els, complete = _iter_elements(path, "tripinfo")
    for el in els:
        em = el.find("emissions")
        arrival = _f(el, "arrival")
        rows.append(
            {
                "id": el.attrib.get("id", ""),
                "vtype": el.attrib.get("vType", ""),
                "depart": _f(el, "depart"),
                "arrival": arrival if arrival >= 0 else math.nan,
                "finished": int(arrival >= 0),
                "travel_time_s": _f(el, "duration"),
                "route_length_m": _f(el, "routeLength"),
                "time_loss_s": _f(el, "timeLoss"),
                "waiting_time_s": _f(el, "waitingTime"),
                "stops": _f(el, "waitingCount"),
                "depart_delay_s": _f(el, "departDelay"),
                "fuel_mg": _f(em, "fuel_abs") if em is not None else math.nan,
                "co2_mg": _f(em, "CO2_abs") if em is not None else math.nan,
            }
        )
    return pd.DataFrame(rows, columns=TRIP_COLUMNS), complete


#: edgeData attribute -> column (units: s, veh/km, veh/km/lane, %, m/s, veh/h, m/s, -, s, s, m,
#: counts); ``flow`` is SUMO's density x speed, ``speedRelative`` speed / speed limit
EDGE_FIELDS = {
    "sampledSeconds": "sampled_s",
    "density": "density_veh_km",
    "laneDensity": "lane_density_veh_km",
    "occupancy": "occupancy_pct",
    "speed": "speed_m_s",
    "flow": "flow_veh_h",
    "speedRelative": "speed_relative",
    "traveltime": "traveltime_s",
    "waitingTime": "waiting_time_s",
    "timeLoss": "time_loss_s",
    "distance": "distance_m",
    "entered": "entered",
    "left": "left",
    "departed": "departed",
    "arrived": "arrived",
    "laneChangedFrom": "lane_changed_from",
    "laneChangedTo": "lane_changed_to",
}
#: edge columns of the whole window: means over intervals weighted by the interval length
#: (SUMO's density, occupancy and flow are per interval length) or by sampled seconds
#: (speed = distance / sampled seconds); counts and times are summed
BY_DURATION = ("density_veh_km", "lane_density_veh_km", "occupancy_pct", "flow_veh_h")
BY_SAMPLED = ("speed_m_s", "speed_relative")


def read_edgedata(path: Path) -> tuple[pd.DataFrame, bool]:
    """Per interval and edge: SUMO's edgeData values (see :data:`EDGE_FIELDS`)."""
    rows = []
    els, complete = _iter_elements(path, "interval")
    for iv in els:
        b, e = _f(iv, "begin"), _f(iv, "end")
        for ed in iv.iter("edge"):
            row: dict[str, Any] = {"begin": b, "end": e, "edge": ed.attrib.get("id", "")}
            for key, col in EDGE_FIELDS.items():
                row[col] = _f(ed, key)
            rows.append(row)
    return pd.DataFrame(rows, columns=["begin", "end", "edge", *EDGE_FIELDS.values()]), complete


def read_tripinfo_empty() -> pd.DataFrame:
    return pd.DataFrame(columns=TRIP_COLUMNS)


def read_edgedata_empty() -> pd.DataFrame:
    return pd.DataFrame(columns=["begin", "end", "edge", *EDGE_FIELDS.values()])
