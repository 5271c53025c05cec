"""Test-only fault injection: with this folder on PYTHONPATH every Python process (the
CLI, the sweep and its spawned workers) registers controller ``_fault``.

``_fault`` drives every CAV towards its leader's speed and gap (a P-law; gain from
``<params.model>/gain.txt`` when ``params.model`` names a folder, so a run's result
depends on that folder's contents, as with a trained model). The environment variable
``KOOPSUMO_TEST_FAULT`` lists faults separated by ``;``, each injected at one step of
the runs it applies to, e.g. ``seed=3,step=15,signal=SIGTERM,target=self``. Keys, in
the order they act:

- ``seed``: only the run whose scenario seed is this one injects;
- ``once=<file>``: inject only if ``<file>`` did not exist yet (it is created), so a run
  that is run again (a retried sweep task) is not hit twice;
- ``touch=<file>``: create the file (tells another run this one got here);
- ``wait=<file>``: wait until the file exists (at most 60 s; polling);
- ``ignore=SIGTERM``: this process ignores SIGTERM from then on (a run that does not
  end when told to, as a controller that swallowed the signal);
- ``swap=<folder>``: the folder is replaced by ``<folder>.new`` (rename, then rename);
- ``signal`` (SIGTERM, SIGINT, SIGKILL) sent to ``target`` ``self`` (this process) or
  ``parent`` (for a sweep worker: the sweep process).

The trigger is a step count, so each fault lands at the same point of its run.
"""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path


def _faults(scenario) -> list[dict[str, str]]:
    out = []
    for part in os.environ.get("KOOPSUMO_TEST_FAULT", "").split(";"):
        spec = dict(item.split("=", 1) for item in part.split(",") if "=" in item)
        if not spec or ("seed" in spec and (scenario is None or int(spec["seed"]) != int(scenario.seed))):
            continue
        out.append(spec)
    return out


def _inject(spec: dict[str, str]) -> None:
    if "once" in spec:
        try:
            os.close(os.open(spec["once"], os.O_CREAT | os.O_EXCL | os.O_WRONLY))
        except FileExistsError:
            return
    if "touch" in spec:
        Path(spec["touch"]).touch()
    if "wait" in spec:
        deadline = time.monotonic() + 60
        while not Path(spec["wait"]).exists() and time.monotonic() < deadline:
            time.sleep(0.01)
    if "ignore" in spec:
        signal.signal(getattr(signal, spec["ignore"]), signal.SIG_IGN)
    if "swap" in spec:
        d = Path(spec["swap"])
        os.replace(d, d.with_name(d.name + ".old"))
        os.replace(d.with_name(d.name + ".new"), d)
    if "signal" in spec:
        pid = os.getppid() if spec.get("target") == "parent" else os.getpid()
        os.kill(pid, getattr(signal, spec["signal"]))


def _register() -> None:
    try:
        import numpy as np

        from koopsumo.control.base import ZeroTimingMixin, register
    except Exception:  # not a koopsumo environment
        return

    @register("_fault")
    class Fault(ZeroTimingMixin):
        name = "_fault"
        drives_cavs = True

        def __init__(self, params, scenario=None):
            self.k = 0
            self.faults = _faults(scenario)
            model = params.get("model")
            gain = Path(model) / "gain.txt" if model else None
            self.gain = float(gain.read_text()) if gain is not None and gain.is_file() else 0.5

        def reset(self, obs):
            pass

        def act(self, obs):
            self.k += 1
            for spec in self.faults:
                if self.k == int(spec.get("step", 1)):
                    _inject(spec)
            i = obs.cav_indices
            a = np.clip(self.gain * (obs.speed[i - 1] - obs.speed[i]) + 0.1 * (obs.gap[i] - 30.0), -3, 1.5)
            return {obs.ids[k]: float(obs.speed[k] + obs.dt * ak) for k, ak in zip(i, a, strict=False)}


_register()
