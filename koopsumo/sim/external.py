"""Session on your own SUMO scenario: a .sumocfg, or a net plus route files, via libsumo.

Before the run, :func:`prepare_run_files` writes ``run.sumocfg`` into the output folder
with SUMO's own ``--save-configuration`` (paths relative to that folder): your config's
options, plus the ones a koopsumo run needs:

- ``--step-length`` = the scenario's ``dt`` (the model's step; a different
  step-length in your config is replaced and reported as a warning),
- ``--seed``, ``--begin`` (your config's, default 0), ``--end`` = begin + duration,
- ``--collision.action`` (``outputs.collision_action``), ``--collision.mingap-factor 0``
  (a collision is a real overlap), ``--default.action-step-length`` = dt,
- ``sumo.options`` (extra options, one token each).

The net, route and additional files are copied into ``inputs/`` next to it
(``sumo.copy_inputs: false`` references the originals instead), and every output
option of your config (tripinfo, summary, ...) is redirected into the output folder,
so ``sumo-gui -c run.sumocfg`` replays the same traffic without koopsumo (the CAVs
then drive by their SUMO model, as with controller ``none``). The run itself adds the
FCD output on the command line only.
"""

from __future__ import annotations

import shutil
import subprocess
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import sumolib

from koopsumo import netmetrics
from koopsumo.config import Scenario, SumoSpec
from koopsumo.errors import ConfigError, SimulationError
from koopsumo.sim.network import check_network_names
from koopsumo.sim.session import LibsumoLifecycle, start_libsumo, sumo_command, sumo_error

#: file options of a .sumocfg that are copied into the output folder
FILE_OPTIONS = ("net-file", "route-files", "additional-files")


@dataclass
class RunFiles:
    """What :func:`prepare_run_files` wrote and decided."""

    sumocfg: Path
    begin: float  #: [s]
    duration: float  #: [s]
    inputs: list[Path] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


def read_sumocfg(path: Path) -> dict[str, str]:
    """Option name -> value of a .sumocfg (every element with a ``value``, any section)."""
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ConfigError(f"sumo.config: {str(path)!r} is not a readable SUMO configuration ({exc})") from None
    return {el.tag: el.attrib["value"] for el in root.iter() if "value" in el.attrib}


def _split(value: str | None, base: Path) -> list[Path]:
    if not value:
        return []
    return [
        (base / p.strip()) if not Path(p.strip()).is_absolute() else Path(p.strip())
        for p in value.split(",")
        if p.strip()
    ]


def _time(value: str | None, key: str, default: float | None) -> float | None:
    if value is None or value == "":
        return default
    try:
        return float(value)
    except ValueError:
        pass
    try:  # SUMO also accepts [[d:]h:]m:s
        parts = [float(x) for x in value.split(":")]
    except ValueError:
        raise ConfigError(f"sumo.config: {key} {value!r} is not a time; allowed: seconds") from None
    return float(sum(x * f for x, f in zip(reversed(parts), (1, 60, 3600, 86400), strict=False)))


def _copy(paths: list[Path], dest: Path, used: set[str]) -> list[Path]:
    out = []
    for p in paths:
        name = p.name
        k = 1
        while name in used:
            name, k = f"{k}_{p.name}", k + 1
        used.add(name)
        dest.mkdir(parents=True, exist_ok=True)
        shutil.copy2(p, dest / name)
        out.append(dest / name)
    return out


def sumo_spec(sc: Scenario) -> SumoSpec:
    """The scenario's ``sumo`` section (this module runs only scenarios that have one)."""
    assert sc.sumo is not None, "an external-network run needs a 'sumo' section"
    return sc.sumo


def input_files(sc: Scenario) -> tuple[dict[str, str], Path | None, dict[str, list[Path]]]:
    """(config options, config path, {net, routes, additional} resolved paths)."""
    spec = sumo_spec(sc)
    if spec.config is None and spec.net is None:
        raise ConfigError("sumo: names no network; allowed: sumo.config (a .sumocfg) or sumo.net + sumo.routes")
    cfg = sc.resolve_path(spec.config).resolve() if spec.config else None
    opts = read_sumocfg(cfg) if cfg else {}
    base = cfg.parent if cfg else Path(sc.base_dir)
    files = {
        "net": [sc.resolve_path(spec.net).resolve()] if spec.net else _split(opts.get("net-file"), base),
        "routes": [sc.resolve_path(p).resolve() for p in spec.routes] or _split(opts.get("route-files"), base),
        "additional": (
            [sc.resolve_path(p).resolve() for p in spec.additional] or _split(opts.get("additional-files"), base)
        ),
    }
    if not files["net"]:
        raise ConfigError(f"sumo.config: {spec.config!r} names no net-file; allowed: a config with <net-file>")
    for key, paths in files.items():
        for p in paths:
            if not p.is_file():
                what = "is a folder" if p.is_dir() else "does not exist"
                raise ConfigError(f"sumo.{key}: {str(p)!r} {what}; allowed: an existing file")
    return opts, cfg, files


def run_window(sc: Scenario, opts: dict[str, str] | None = None) -> tuple[float, float]:
    """(begin, duration) of the run [s]: the config's begin (default 0); the scenario's
    ``duration`` when set, else the config's end - begin, else the default duration.

    Raises ConfigError when the metrics window would be empty (``sumo.warmup`` not
    shorter than the duration) or the config's end is not after its begin (without
    ``duration``), before anything is written.
    """
    if opts is None:
        opts = input_files(sc)[0]
    begin = float(_time(opts.get("begin"), "begin", 0.0) or 0.0)  # the default: never None
    end = _time(opts.get("end"), "end", None)
    if "duration" not in sc.model_fields_set and end is not None and 0 <= end <= begin:
        raise ConfigError(
            f"sumo.config: the config's end {end:g} s is not after its begin {begin:g} s (sumo -c refuses it); "
            "allowed: end > begin, or set duration in the scenario"
        )
    if "duration" in sc.model_fields_set or end is None or end < 0:
        duration = float(sc.duration)
    else:
        duration = float(end - begin)
    if sumo_spec(sc).warmup >= duration:
        raise ConfigError(
            f"sumo.warmup: {sumo_spec(sc).warmup:g} s is not shorter than the run's duration "
            f"{duration:g} s, so no step would count for the metrics; allowed: warmup < duration "
            f"(set duration, or the config's end)"
        )
    return begin, duration


def prepare_run_files(sc: Scenario, folder: Path) -> RunFiles:
    """Copy the inputs into ``folder`` and write ``folder/run.sumocfg`` (see module doc)."""
    folder = Path(folder)
    opts, cfg, files = input_files(sc)
    check_network_names(sumo_spec(sc), files)  # vType, lane and edge ids the scenario names exist
    warnings: list[str] = []
    begin, duration = run_window(sc, opts)
    step = _time(opts.get("step-length"), "step-length", None)
    if step is not None and abs(step - sc.dt) > 1e-9:
        warnings.append(f"sumo: the config's step-length {step} s is replaced by dt {sc.dt} s (the model's step)")
    used: set[str] = set()
    if sumo_spec(sc).copy_inputs:
        files = {k: _copy(v, folder / "inputs", used) for k, v in files.items()}
    out_cfg = folder / "run.sumocfg"
    argv = [sumolib.checkBinary("sumo")] + (["-c", str(cfg)] if cfg else [])
    argv += ["--net-file", ",".join(str(p) for p in files["net"])]
    if files["routes"]:
        argv += ["--route-files", ",".join(str(p) for p in files["routes"])]
    if files["additional"]:
        argv += ["--additional-files", ",".join(str(p) for p in files["additional"])]
    argv += [
        "--step-length",
        f"{sc.dt}",
        "--seed",
        str(sc.seed),
        "--begin",
        f"{begin}",
        "--end",
        f"{begin + duration + sc.dt:.3f}",
        "--collision.action",
        sc.outputs.collision_action,
        "--collision.mingap-factor",
        "0",
        "--default.action-step-length",
        f"{sc.dt}",
        *sumo_spec(sc).options,
        "--save-configuration",
        str(out_cfg),
        "--save-configuration.relative",
        "true",
    ]
    res = subprocess.run(argv, capture_output=True, text=True, cwd=str(folder))
    if res.returncode != 0 or not out_cfg.is_file():
        raise SimulationError(f"SUMO rejected the configuration: {sumo_error(res.stderr, res.stdout, res.returncode)}")
    _redirect_outputs(out_cfg)
    inputs = [p for v in files.values() for p in v]
    return RunFiles(out_cfg, float(begin), duration, inputs, warnings)


def config_additional(cfg: Path) -> list[str]:
    """The additional files a saved config names, as absolute paths (netm: the network
    metrics' own additional file is appended to these on the command line)."""
    return [str(p) for p in _split(read_sumocfg(cfg).get("additional-files"), cfg.parent)]


def _redirect_outputs(cfg: Path) -> None:
    """Point every output option of the saved config into its own folder."""
    tree = ET.parse(cfg)
    changed = False
    for section in tree.getroot().iter("output"):
        for el in section:
            val = el.attrib.get("value", "")
            if val and el.tag not in ("precision", "human-readable-time") and val.lower() not in ("true", "false"):
                el.set("value", ",".join(Path(v.strip()).name for v in val.split(",")))
                changed = True
    if changed:
        tree.write(cfg, encoding="UTF-8", xml_declaration=True)


class ExternalSession(LibsumoLifecycle):
    """libsumo on ``run.sumocfg``; counts collisions, teleports, departures, arrivals.

    Args:
        sc: the validated scenario (with a ``sumo`` section).
        files: from :func:`prepare_run_files`.
        fcd_path: SUMO FCD output (``.xml``) or None.
        gui: run sumo-gui instead of sumo (needs a display).
    """

    def __init__(self, sc: Scenario, files: RunFiles, fcd_path: Path | None = None, gui: bool = False) -> None:
        self.sc, self.files, self.fcd_path, self.gui = sc, files, fcd_path, gui
        self.dt = float(sc.dt)
        self.n_steps = int(round(files.duration / sc.dt))  # as the generated-road session
        self.collisions = 0
        self.collided_ids: set[str] = set()
        self.teleports = 0
        self.departed = 0
        self.arrived = 0
        self.emergency_stops = 0
        self.events: list[dict[str, Any]] = []
        self._running = False
        self.traci: Any = None

    def __enter__(self) -> ExternalSession:
        import libsumo

        self.traci = libsumo
        cmd = sumo_command(self.files.sumocfg, self.gui, self.fcd_path, [])
        cmd += netmetrics.sumo_output_options(
            self.files.sumocfg.parent,
            self.files.begin + sumo_spec(self.sc).warmup,
            self.files.begin + self.files.duration,
            additional=config_additional(self.files.sumocfg),
        )
        # the user's files are loaded once in a subprocess first: libsumo crashes the whole
        # process on some broken inputs
        start_libsumo(cmd, self.files.sumocfg, [])
        self._running = True
        return self

    def step(self) -> None:
        """Advance SUMO by dt; count what happened in that step."""
        self.traci.simulationStep()
        self._count_step_events()
        sim = self.traci.simulation
        self.departed += sim.getDepartedNumber()
        self.arrived += sim.getArrivedNumber()
        self.emergency_stops += sim.getEmergencyStoppingVehiclesNumber()

    def finished(self) -> bool:
        """No vehicle in the network and none still to come."""
        return self.traci.simulation.getMinExpectedNumber() == 0

    def extras(self, ids: list[str]) -> dict[str, np.ndarray]:
        """Per-vehicle x, y [m], fuel [mg/s], CO2 [mg/s] at the current step."""
        v = self.traci.vehicle
        xy = np.array([v.getPosition(i) for i in ids]).reshape(-1, 2)
        return {
            "x": xy[:, 0],
            "y": xy[:, 1],
            "fuel_mg_s": np.array([v.getFuelConsumption(i) for i in ids]),
            "co2_mg_s": np.array([v.getCO2Emission(i) for i in ids]),
        }
