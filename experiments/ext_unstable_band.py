"""Beyond the paper: the Fig. 11 penetration sweep under a head disturbance inside the
string-unstable band of the car IDM (head.omega = 0.1 rad/s, |Gamma| = 1.021 per car at
25 m/s, unstable below 0.142 rad/s; docs/DESIGN.md), where the uncontrolled platoon
amplifies the wave instead of carrying it.

Runs ``sumo_scenarios/sweeps/unstable_band.yaml``; writes
``results/experiments/ext_unstable_band/`` (same figures and table as Fig. 11).

    python experiments/ext_unstable_band.py [--quick] [--seeds 1 2 3] [--model ...]
"""

from __future__ import annotations

import paperlib as pl
from fig11_penetration import report

EXP = "ext_unstable_band"


def main() -> None:
    args = pl.parser(__doc__).parse_args()
    raw, folder, notes = pl.prepare("unstable_band", args)
    df = pl.run(EXP, raw, folder, args)
    report(
        EXP,
        df,
        pl.exp_dir(EXP, args),
        "Extension — penetration sweep, head omega = 0.1 rad/s",
        notes + ["0 %: no CAV, so the controller is 'none'"],
        "unstable",
    )


if __name__ == "__main__":
    main()
