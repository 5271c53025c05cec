"""Beyond the paper: the Fig. 11 penetration sweep behind a measured human leader.

The head follows ``sumo_scenarios/traces/openacc_platoon3_leader.csv``: the OpenACC
AstaZero platoon-3 leader speed (25 -> 16.5 -> 25 -> 16.5 m/s in 180 s; the window and
its +0.29 m/s offset are documented in ``experiments/make_openacc_trace.py``, which
rebuilds the file). Runs ``sumo_scenarios/sweeps/real_leader.yaml``; writes
``results/experiments/ext_real_leader/`` (same figures and table as Fig. 11). v_std and
h_std are taken over the whole run (a trace has no disturbance start).

    python experiments/ext_real_leader.py [--quick] [--seeds 1 2 3] [--model ...]
"""

from __future__ import annotations

import paperlib as pl
from fig11_penetration import report

EXP = "ext_real_leader"


def main() -> None:
    args = pl.parser(__doc__).parse_args()
    raw, folder, notes = pl.prepare("real_leader", args)
    df = pl.run(EXP, raw, folder, args)
    report(
        EXP,
        df,
        pl.exp_dir(EXP, args),
        "Extension — penetration sweep behind the OpenACC leader trace",
        notes + ["0 %: no CAV, so the controller is 'none'"],
        "real_leader",
        t_from=0.0,
    )


if __name__ == "__main__":
    main()
