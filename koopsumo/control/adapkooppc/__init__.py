"""Controller ``adapkooppc``: the composition-adaptive deep Koopman MPC (paper Section 4).

:mod:`.controller` (the controller), :mod:`.settings` (its parameters, model lookup
and checks).
"""

from __future__ import annotations

from koopsumo.control.adapkooppc.controller import AdapKoopPC
from koopsumo.control.adapkooppc.settings import DEFAULT_MODEL, AdapKoopPCSettings, parse_params, resolve_model_path

__all__ = [
    "DEFAULT_MODEL",
    "AdapKoopPC",
    "AdapKoopPCSettings",
    "parse_params",
    "resolve_model_path",
]

#: this module is the built-in controller of its name (koopsumo.control.registry)
CONTROLLER = "controller:AdapKoopPC"
