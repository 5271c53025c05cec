"""One list of koopsumo's metrics: each number a run reports, once, with its label, unit,
which way is better and what it means.

The sweep's results table (:mod:`koopsumo.sweeps.results`), the report's tables and page
(:mod:`koopsumo.report`) and the experiments read names, labels, units and directions
from here; docs/OUTPUTS.md documents every entry and nothing else as a metric
(tests/test_metric_registry.py checks both ways, units included). A metric is one number
(or flag) per run, by its key in metrics.json or, for the timings derived from
``controller_ms`` and timings.csv, by its column in results.csv.

``better``: ``lower``, ``higher`` or ``none`` (a count or setting with no better side).
``relative``: a change against a baseline is given in % of it; False for timings (a
controller's time per step against ``none``'s near-zero time is no percentage change:
the difference in the unit is shown instead).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

Better = Literal["lower", "higher", "none"]


@dataclass(frozen=True)
class Metric:
    key: str
    label: str
    unit: str  # SI, ASCII ("m/s^2"); "-" for a count or a pure number
    better: Better
    description: str
    relative: bool = True

    @property
    def axis_label(self) -> str:
        """``label [unit]`` (for a plot axis or a column head)."""
        return f"{self.label} [{self.unit}]"


def _m(key: str, label: str, unit: str, better: Better, description: str, relative: bool = True) -> Metric:
    return Metric(key, label, unit, better, description, relative)


_LIST = (
    # oscillation and safety, both kinds of run (metrics.json)
    _m("v_std", "speed std, pooled", "m/s", "lower", "pooled over followers and steps with t >= t0"),
    _m("h_std", "gap std", "m", "lower", "pooled std of the followers' gaps, t >= t0"),
    _m("max_abs_accel", "max |acceleration|", "m/s^2", "lower", "over followers, whole run"),
    _m("min_gap", "min gap", "m", "higher", "over followers, whole run"),
    _m("min_ttc", "min time to collision", "s", "higher", "min gap / closing speed where closing"),
    _m("mean_speed", "mean speed", "m/s", "higher", "over followers, whole run"),
    _m("collisions", "collisions", "-", "lower", "SUMO collisions (real overlaps)"),
    _m("emergency_brakes", "emergency brakes", "-", "lower", "onsets of a deceleration >= 9 m/s^2, followers"),
    _m("emergency_brakes_cav", "emergency brakes, CAVs", "-", "lower", "onsets of a deceleration >= 9 m/s^2, CAVs"),
    _m("hard_brakes", "hard brakes", "-", "lower", "onsets of a deceleration >= 6 m/s^2, followers"),
    _m("hard_brakes_cav", "hard brakes, CAVs", "-", "lower", "onsets of a deceleration >= 6 m/s^2, CAVs"),
    _m("safety_interventions", "safety-filter interventions", "-", "lower", "commands the safety filter changed"),
    _m("safety_gap_cap", "safety: gap caps", "-", "lower", "interventions whose strongest kind was the gap cap"),
    _m("safety_braking_cap", "safety: braking caps", "-", "lower", "interventions by the braking-distance cap"),
    _m("safety_speed_cap", "safety: speed caps", "-", "lower", "commands above the vType's maxSpeed, cut to it"),
    _m("safety_accel_cap", "safety: acceleration caps", "-", "lower", "interventions by the acceleration bound"),
    _m("safety_standstill_clip", "safety: standstill clips", "-", "lower", "negative speeds clipped to standstill"),
    _m("safety_emergency", "safety: emergency brakings", "-", "lower", "braking harder than a_min to avoid a crash"),
    _m("solver_failures", "solver failures", "-", "lower", "QP solves that did not return solved"),
    _m("solves", "QP solves", "-", "none", "QPs attempted, one per controlled system and step"),
    _m("fuel_l", "fuel", "l", "lower", "SUMO fuel of the followers at 745 g/l"),
    _m("co2_g", "CO2", "g", "lower", "SUMO CO2 of the followers"),
    _m("stalls", "stalls", "-", "lower", "a controlled vehicle standing > 3 s while its leader drives away"),
    _m("stall_time_s", "stall time", "s", "lower", "time spent in stalls"),
    _m("partial", "partial", "bool", "none", "the run did not finish"),
    # run bookkeeping
    _m("teleports", "teleports", "-", "lower", "SUMO teleports"),
    _m("n_events", "events", "-", "lower", "collision, teleport and vehicle-lost events"),
    _m("controller_errors", "controller errors", "-", "lower", "controller calls that raised"),
    _m("nonfinite_observations", "non-finite observations", "-", "lower", "steps with a non-finite observation"),
    _m("nonfinite_commands", "non-finite commands", "-", "lower", "steps with a command that is no finite number"),
    _m("unknown_command_ids", "unknown command ids", "-", "lower", "commands for ids not in the system, ignored"),
    _m("safety_nonfinite_commands", "safety: non-finite commands", "-", "lower", "no finite command at the filter"),
    _m("slack_active_steps", "slack-active steps", "-", "lower", "steps with a QP slack active"),
    _m("n_vehicles", "vehicles", "-", "none", "vehicles in the chain / in the network"),
    _m("n_cav", "CAVs", "-", "none", "CAVs in the chain / in the network"),
    _m("duration_s", "simulated time", "s", "none", "simulated duration"),
    _m("steps", "steps", "-", "none", "simulation steps"),
    _m("wall_s", "wall time", "s", "lower", "wall-clock time of the run", relative=False),
    _m("real_time_factor", "real-time factor", "-", "higher", "simulated s per wall s", relative=False),
    _m("sumo_ms_median", "SUMO step, median", "ms", "lower", "wall time of one simulationStep", relative=False),
    # own scenario only
    _m("begin_s", "begin", "s", "none", "the simulation's begin time"),
    _m("metrics_from_s", "metrics from", "s", "none", "t0: begin + sumo.warmup"),
    _m("v_std_mean_per_vehicle", "speed std, per vehicle", "m/s", "lower", "mean of each vehicle's speed std"),
    _m("accel_std", "acceleration std", "m/s^2", "lower", "pooled std of acceleration, t >= t0"),
    _m("systems_formed", "systems formed", "-", "none", "local systems formed, whole run"),
    _m("systems_dissolved", "systems dissolved", "-", "none", "local systems dissolved, whole run"),
    _m("system_membership_changes", "membership changes", "-", "none", "steps x systems whose members changed"),
    _m("n_systems_max", "systems, max", "-", "none", "most local systems at one step"),
    _m("n_systems_mean", "systems, mean", "-", "none", "mean local systems per step"),
    _m("mean_system_size", "system size, mean", "-", "none", "vehicles per system, head excluded"),
    _m("cav_takeovers", "CAV takeovers", "-", "none", "CAVs put under control"),
    _m("cav_releases", "CAV releases", "-", "none", "CAVs handed back to SUMO"),
    _m("controllers_created", "controllers created", "-", "none", "controller instances, one per live system"),
    _m("lane_changes", "lane changes", "-", "none", "lane changes within an edge, all vehicles"),
    _m("lane_changes_cav", "lane changes, CAVs", "-", "none", "lane changes within an edge, CAVs"),
    _m("vehicles_seen", "vehicles seen", "-", "none", "vehicles seen in the run"),
    _m("cavs_seen", "CAVs seen", "-", "none", "CAVs seen in the run"),
    _m("departed", "departed", "-", "none", "vehicles departed"),
    _m("arrived", "arrived", "-", "none", "vehicles arrived"),
    _m("emergency_stops_sumo", "SUMO emergency stops", "-", "lower", "SUMO's emergency-stopping count"),
    # flow metrics: every vehicle after the warm-up (koopsumo.flow_metrics)
    _m("flow_v_std", "flow speed std, pooled", "m/s", "lower", "every vehicle and step after the warm-up"),
    _m("flow_v_std_vehicle", "flow speed std, per vehicle", "m/s", "lower", "mean of per-vehicle speed stds"),
    _m("flow_mean_speed", "flow mean speed", "m/s", "higher", "mean speed over the same samples"),
    _m("flow_fuel_g_per_vkm", "flow fuel per vehicle-km", "g/km", "lower", "fuel burnt / distance driven"),
    _m("flow_h_std_hdv", "HDV gap std", "m", "lower", "pooled gap std of the HDVs only"),
    _m("cav_min_accel", "hardest CAV braking", "m/s^2", "higher", "the most negative CAV acceleration"),
    _m("cav_decel_onsets", "CAV decelerations", "-", "lower", "CAV brakings beyond the threshold, one per episode"),
    _m("cav_decel_threshold", "CAV deceleration threshold", "m/s^2", "none", "outputs.decel_threshold"),
    # network metrics (koopsumo.netmetrics totals, as net_<key>)
    _m("net_vehicles", "vehicles (tripinfo)", "-", "none", "vehicles in the measured window"),
    _m("net_finished", "finished trips", "-", "none", "trips that ended inside the run"),
    _m("net_arrived", "arrivals", "-", "none", "trips that ended at or after since_s"),
    _m("net_throughput_veh_h", "throughput", "veh/h", "higher", "vehicles leaving the network per hour"),
    _m("net_travel_time_mean_s", "travel time", "s", "lower", "mean tripinfo duration of the finished trips"),
    _m("net_delay_mean_s", "delay (SUMO timeLoss)", "s", "lower", "mean timeLoss of the finished trips"),
    _m("net_delay_s_per_km", "delay per vehicle-km", "s/km", "lower", "summed timeLoss / vehicle-km"),
    _m("net_stops_mean", "stops per vehicle", "-", "lower", "mean waitingCount"),
    _m("net_stops_per_km", "stops per vehicle-km", "1/km", "lower", "summed stops / vehicle-km"),
    _m("net_trip_speed_m_s", "trip speed", "m/s", "higher", "summed distance / summed travel time"),
    _m("net_vkt_km", "vehicle-km", "km", "none", "vehicle-kilometres travelled"),
    _m("net_fuel_g_per_vkm", "fuel per vehicle-km", "g/km", "lower", "summed fuel / vehicle-km"),
    _m("net_fuel_l_per_100km", "fuel per 100 km", "l/100km", "lower", "the same at 745 g/l"),
    _m("net_co2_g_per_vkm", "CO2 per vehicle-km", "g/km", "lower", "summed CO2 / vehicle-km"),
    _m("net_cav_control_share", "CAV control share", "-", "none", "share of CAV steps under control"),
    _m("net_edge_speed_mean_m_s", "edge speed (edgeData)", "m/s", "higher", "mean edge speed, weighted by time"),
    # controller time per step (results.csv; the report's ctrl_total_median_ms)
    *(
        _m(f"ctrl_{p}_{s}_ms", f"controller {w}time per step, {s}", "ms", "lower", f"{s} of timings.csv {p}_ms", False)
        for p, w in (("total", ""), ("encode", "encode "), ("assemble", "assemble "), ("solve", "solve "))
        for s in ("median", "p99")
    ),
    _m("ctrl_total_mean_ms", "controller time per step, mean", "ms", "lower", "mean of timings.csv total_ms", False),
    _m("act_mean_ms", "act call, mean", "ms", "lower", "wall time of the controller call, mean", False),
    _m("act_p99_ms", "act call, p99", "ms", "lower", "wall time of the controller call, p99", False),
)

#: every metric by key, in the order above
METRICS: dict[str, Metric] = {m.key: m for m in _LIST}
if len(METRICS) != len(_LIST):  # pragma: no cover - a key listed twice
    raise RuntimeError("koopsumo.metric_registry: a metric key is listed twice")

#: entries of the metrics tables of docs/OUTPUTS.md that are not one number per run (the
#: page names a few more, in words: vehicle_order, events, error, controller, out_dir)
NOT_METRICS = frozenset(
    {
        "v_std_per_vehicle",
        "controller_ms",
        "interrupted_by",
        "source",
        "sumocfg",
        "cav_releases_by_reason",
        "class_fallbacks",
        "warnings",
        "controller_summary",
    }
)


def metric(key: str) -> Metric:
    """The registry's entry; KeyError naming the key when it is none."""
    try:
        return METRICS[key]
    except KeyError:
        raise KeyError(f"{key!r} is no metric of koopsumo.metric_registry") from None


def keys(*names: str) -> tuple[str, ...]:
    """``names``, each checked to be a metric (KeyError otherwise): a selection of metrics."""
    for n in names:
        metric(n)
    return names


#: the metric columns of a sweep's results.csv, in order (koopsumo.sweeps.results)
RESULT_COLUMNS = keys(
    "v_std", "h_std", "max_abs_accel", "min_gap", "min_ttc", "mean_speed", "collisions", "emergency_brakes",
    "safety_interventions", "solver_failures", "fuel_l", "co2_g", "ctrl_total_median_ms", "ctrl_total_p99_ms",
    "ctrl_total_mean_ms", "act_mean_ms", "act_p99_ms", "ctrl_encode_median_ms", "ctrl_encode_p99_ms",
    "ctrl_assemble_median_ms", "ctrl_assemble_p99_ms", "ctrl_solve_median_ms", "ctrl_solve_p99_ms", "wall_s",
    "real_time_factor", "steps", "duration_s", "n_vehicles", "n_cav", "teleports", "partial",
)  # fmt: skip

#: the report's headline table of runs, in order (missing keys are skipped)
HEADLINE = keys(
    "v_std", "v_std_mean_per_vehicle", "h_std", "mean_speed", "net_throughput_veh_h", "net_travel_time_mean_s",
    "net_delay_mean_s", "net_delay_s_per_km", "net_stops_mean", "net_fuel_g_per_vkm", "net_co2_g_per_vkm",
    "net_edge_speed_mean_m_s", "net_cav_control_share", "max_abs_accel", "collisions", "safety_interventions",
    "ctrl_total_median_ms",
)  # fmt: skip

#: the report's sweep summary and curves, in order
SWEEP_SUMMARY = keys(
    "net_throughput_veh_h", "net_travel_time_mean_s", "v_std", "v_std_mean_per_vehicle", "net_fuel_g_per_vkm",
    "net_co2_g_per_vkm", "net_delay_s_per_km", "net_stops_mean", "h_std", "net_cav_control_share",
    "safety_interventions", "ctrl_total_median_ms",
)  # fmt: skip
