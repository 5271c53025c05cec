"""Network metrics of one run from SUMO's own outputs (docs/OUTPUTS.md, *network metrics*).

Before the run, :func:`sumo_output_options` gives the SUMO options that make SUMO write
what a traffic engineer measures, into the run folder:

- ``tripinfo.xml``: one ``<tripinfo>`` per vehicle (``--tripinfo-output``, with
  ``--tripinfo-output.write-unfinished`` so vehicles still in the network at the end are
  written too), with an ``<emissions>`` child from the emissions device on every vehicle
  (``--device.emissions.probability 1``; fuel and CO2 as SUMO's emission model computes
  them, in mg);
- ``edgedata.xml``: SUMO edgeData per edge in intervals of ``period`` s from the
  simulation's begin (declared in an additional file ``netm.add.xml``); the whole-run
  values per edge aggregate the intervals that start at or after ``since``.

After the run, :func:`write_network_metrics` parses these files and writes
``network_metrics.json`` (totals, by role, by vehicle class, by vType),
``network_vehicles.csv`` (per vehicle), ``network_edges.csv`` (per edge, whole run) and
``network_edges_t.csv`` (per edge and interval); it returns the headline numbers
(``net_*``) for metrics.json. Every number is SUMO's (travel time = tripinfo
``duration``, delay = ``timeLoss``, stops = ``waitingCount``, edge ``density``, ``speed``);
only sums, means and ratios of them are formed here. This package depends on nothing
else of koopsumo, so every layer may call it. SUMO's files and their parsing:
:mod:`koopsumo.netmetrics.sumo_files`; the summaries: :mod:`koopsumo.netmetrics.summary`.
"""

from __future__ import annotations

from koopsumo.netmetrics.summary import (
    HEADLINE,
    control_share,
    edge_table,
    group_summary,
    headline,
    summarise,
    vehicle_table,
    write_network_metrics,
)
from koopsumo.netmetrics.sumo_files import (
    ADDITIONAL,
    BY_DURATION,
    BY_SAMPLED,
    EDGE_FIELDS,
    EDGEDATA,
    FUEL_DENSITY_G_PER_L,
    TRIP_COLUMNS,
    TRIPINFO,
    config_tripinfo,
    edge_period,
    read_edgedata,
    read_edgedata_empty,
    read_tripinfo,
    read_tripinfo_empty,
    sumo_output_options,
)

__all__ = [
    "ADDITIONAL",
    "BY_DURATION",
    "BY_SAMPLED",
    "EDGEDATA",
    "EDGE_FIELDS",
    "FUEL_DENSITY_G_PER_L",
    "HEADLINE",
    "TRIPINFO",
    "TRIP_COLUMNS",
    "config_tripinfo",
    "control_share",
    "edge_period",
    "edge_table",
    "group_summary",
    "headline",
    "read_edgedata",
    "read_edgedata_empty",
    "read_tripinfo",
    "read_tripinfo_empty",
    "summarise",
    "sumo_output_options",
    "vehicle_table",
    "write_network_metrics",
]
