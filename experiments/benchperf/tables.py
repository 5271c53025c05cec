"""Markdown tables of the closed-loop cases."""

from __future__ import annotations

from benchperf.case import PHASES


def _fmt(r: dict, ph: str) -> str:
    return f"{r[ph]['median']:7.2f} /{r[ph]['p99']:7.2f}"


def _md(header: list[str], rows: list[list[str]]) -> None:
    print("| " + " | ".join(header) + " |\n|" + "---|" * len(header))
    for r in rows:
        print("| " + " | ".join(r) + " |")


def side_by_side(results: list[dict]) -> None:
    """Current code against new code, case by case (runs of ``--baseline-src``)."""
    pairs: dict = {}
    for r in results:
        if r.get("code") in ("current", "new"):
            pairs.setdefault(r["label"].rsplit(" (", 1)[0], {})[r["code"]] = r
    rows = []
    for label, pr in pairs.items():
        if len(pr) < 2:
            continue
        c, n = pr["current"], pr["new"]
        ratio = lambda a, b: a / b if b else float("nan")  # noqa: E731
        rows.append(
            [
                label,
                f"{c['assemble_ms']['median']:.2f} / {n['assemble_ms']['median']:.2f}",
                f"{c['total_ms']['median']:.2f} / {n['total_ms']['median']:.2f}",
                f"{c['loop_ms']['median']:.2f} / {n['loop_ms']['median']:.2f}",
                f"{ratio(c['loop_ms']['median'], n['loop_ms']['median']):.2f}",
                f"{c['first_total_ms']:.0f} / {n['first_total_ms']:.0f}",
                f"{c['rtf']:.2f} / {n['rtf']:.2f}",
                f"{c.get('rtf_steps', float('nan')):.2f} / {n.get('rtf_steps', float('nan')):.2f}",
                f"{c['cpu_s']:.1f} / {n['cpu_s']:.1f}",
                f"{c['maxrss_mb']:.0f} / {n['maxrss_mb']:.0f}",
            ]
        )
    if rows:
        print("\nCurrent / new code (same case, run back to back), medians in ms\n")
        _md(
            [
                "case",
                "assemble",
                "controller",
                "loop step",
                "loop ratio",
                "first step",
                "RTF",
                "RTF steps",
                "CPU s",
                "peak MiB",
            ],
            rows,
        )


def report(results: list[dict], starts: list[dict]) -> None:
    """Markdown tables: closed loop, stage shares, QP, encoders, start-up."""
    print("\nClosed loop, ms per step, median / p99 (loop = observe + act + filter + apply + SUMO step)\n")
    _md(
        ["case", "sys", "HDVs", *[p[:-3] for p in PHASES], "first step", "RTF", "RTF steps", "start s", "MiB", "load"],
        [
            [
                r["label"],
                str(r["n_systems"]),
                str(r["n_hdv_encoded"]),
                *[_fmt(r, p) for p in PHASES],
                f"{r['first_total_ms']:.0f}",
                f"{r['rtf']:.2f}",
                f"{r.get('rtf_steps', float('nan')):.2f}",
                f"{r.get('start_s', float('nan')):.2f}",
                f"{r['maxrss_mb']:.0f}",
                f"{r['load'][0]:.1f}-{r['load'][1]:.1f}",
            ]
            for r in results
        ],
    )
    side_by_side(results)
    print("\nShare of the loop's wall time\n")
    keys = ("encode", "assemble", "solve", "controller_other", "sim_and_rest")
    _md(["case", *keys], [[r["label"], *[f"{100 * r['share'][k]:.0f} %" for k in keys]] for r in results])
    qs = [r for r in results if r.get("qp")]
    if qs:
        print("\nQP on the same recorded QPs, median ms; dU = max |U - U_osqp| [m/s^3]\n")
        _md(
            ["case", "OSQP", "DAQP", "SLSQP", "SLSQP/OSQP", "|dU| SLSQP", "|dU| DAQP", "n"],
            [
                [
                    r["label"],
                    f"{r['qp']['osqp_ms']:.3f}",
                    f"{r['qp']['daqp_ms']:.3f}",
                    f"{r['qp']['slsqp_ms']:.2f}",
                    f"{r['qp']['slsqp_over_osqp']:.1f}",
                    f"{r['qp']['max_dU_slsqp']:.1e}",
                    f"{r['qp']['max_dU_daqp']:.1e}",
                    str(r["qp"]["slsqp_n"]),
                ]
                for r in qs
            ],
        )
    es = [r for r in results if r.get("encoders")]
    if es:
        names = list(dict.fromkeys(k for r in es for k in r["encoders"]["ms"]))
        print(
            "\nEncoders on the run's own HDV histories, median ms per call (max rel. deviation from "
            "the model's eager torch in the last row block); free response map / rollout ms\n"
        )
        _md(
            ["case", "HDVs", *names, "free map/rollout"],
            [
                [
                    r["label"],
                    str(r["encoders"]["n_hdv"]),
                    *[f"{r['encoders']['ms'].get(k, float('nan')):.3f}" for k in names],
                    f"{r['free_response']['ms']['sparse_map']:.3f}/{r['free_response']['ms']['rollout']:.3f}",
                ]
                for r in es
            ],
        )
        _md(
            ["case (max rel. dev)", *names],
            [[r["label"], *[f"{r['encoders']['rel_dev'].get(k, float('nan')):.1e}" for k in names]] for r in es],
        )
    if starts:
        print("\nStart-up: spawn of python -m koopsumo.run to the first simulation step\n")
        _md(
            ["run", "median s", "all s", "torch imported", "load"],
            [
                [
                    s["label"],
                    f"{s['median_s']:.2f}",
                    " ".join(f"{t:.2f}" for t in s["seconds"]),
                    str(s["torch_imported"]),
                    f"{s['load']:.1f}",
                ]
                for s in starts
            ],
        )
