"""koopsumo: SUMO co-simulation with deep-Koopman predictive control of CAVs.

Conventions (see README / DESIGN): SI units, dt = 0.12 s, vehicle index 0 is the
head vehicle, gaps are bumper to bumper in metres.
"""

from __future__ import annotations

__version__ = "0.6.0"

DT = 0.12  #: default simulation / model step [s]
P_HISTORY = 31  #: network history length [steps]
F_HORIZON = 15  #: network prediction horizon [steps]
