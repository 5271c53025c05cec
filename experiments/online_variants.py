"""Online adaptation variants against the offline model, on the real sets (issue 28 item 3).

    python experiments/online_variants.py [--model AdapKoopnet-K3] [--out results/online_variants.json]

Data: the OpenACC test split of the evaluator (ZalaZONE + AstaZero human drivers, group
split seed 0, stride 2), reported per site (the two real sets) and pooled. Horizons:
1.2 s (the controller's default, 10 steps) and 1.8 s. Protocol: as the evaluator's
online protocol, a window ending at T may use only its driver's data up to T; a
driver's pieces are taken in id order (earlier pieces are his past).

Variant "kalman": what the data identify over the horizon. In the physics-structured
model the acceleration row gets two driver parameters, an intercept c [m/s^2] and a
leader-gain change dB [1/s] (a(t+1) += c + dB v_l(t)). The multi-step prediction is
exactly linear in theta = [c, dB] (the rows are linear), y_k(theta) = y_k(0) + G_k theta,
so each completed past window of the driver is a linear measurement of theta: a Kalman
filter with the measurement-noise covariance R of the offline model's errors over the
horizon (v and gap, all steps, full covariance, on the VALIDATION split: errors the
model was not trained on), a prior N(0, P0) from the spread of per-driver estimates on
the training and validation splits (empirical Bayes), and a random walk Q = q P0 per
update. Only non-overlapping past windows update (overlapping ones are not independent
measurements). "kalman_c": the intercept alone. The RLS of the acceleration row that
``adapt: true`` ran (removed after this comparison) is in docs/RESULTS.md.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from koopsumo.data.sources import load_events
from koopsumo.data.splits import windows_by_split
from koopsumo.models.loader import load_model
from koopsumo.models.lookup import resolve_model

ROOT = Path(__file__).resolve().parents[1]
_BASES = (ROOT.parent / "shared" / "realdata", ROOT.parents[1] / "shared" / "realdata")
REAL = next((p for p in _BASES if p.is_dir()), _BASES[0])
STEPS = (10, 15)


def driver_of(event_id: str) -> str:
    """The pair of a field piece (``field:<pair>[_s<j>]:<k>``)."""
    pid = event_id.split(":", 1)[1].rsplit(":", 1)[0]
    return pid.rsplit("_s", 1)[0] if "_s" in pid and pid.rsplit("_s", 1)[1].isdigit() else pid


def offline(m, w) -> tuple[np.ndarray, np.ndarray]:
    """(predictions (n, F, 3) [h, v, dv], leader speeds (n, F)) of the linear rollout."""
    s = m.encode(w.history().astype(np.float64))
    vl = w.v_leader().astype(np.float64)
    out = np.empty((len(w), w.F, 3))
    for f in range(w.F):
        s = s @ m.A.T + vl[:, f : f + 1] @ m.B.T
        out[:, f] = s @ m.C.T
    return out, vl


def sensitivities(m, vl: np.ndarray, F: int, n_par: int) -> np.ndarray:
    """G (n, F, 2, n_par): d[h, v](T+k) / d[c, dB] of the rollout, exactly (linear rows)."""
    d = m.A.shape[0]
    e3 = np.zeros(d)
    e3[3] = 1.0
    M = np.empty((F, 3))  # C A^j e3
    x = e3.copy()
    for j in range(F):
        M[j] = m.C @ x
        x = m.A @ x
    M = M[:, :2]  # h, v
    G = np.zeros((len(vl), F, 2, n_par))
    for k in range(1, F + 1):
        G[:, k - 1, :, 0] = M[:k].sum(axis=0)
        if n_par > 1:  # sum_j M[k-1-j] vl_j
            G[:, k - 1, :, 1] = np.einsum("jq,nj->nq", M[:k][::-1], vl[:, :k])
    return G


def errors(pred: np.ndarray, w) -> np.ndarray:
    """(n, 2F) stacked [h, v] errors true - pred over the horizon."""
    true = w.seq[:, w.P :][:, :, [1, 0]].astype(np.float64)
    return (true - pred[:, :, :2]).reshape(len(w), -1)


def per_driver_ls(e: np.ndarray, G: np.ndarray, w, Rinv: np.ndarray) -> np.ndarray:
    """GLS estimate of theta per driver (all its windows): the spread of the prior."""
    drv = np.array([driver_of(w.event_ids[k]) for k in w.event])
    H = G.reshape(len(w), -1, G.shape[-1])
    out = []
    for d in np.unique(drv):
        sel = drv == d
        A = np.einsum("nip,ij,njq->pq", H[sel], Rinv, H[sel])
        b = np.einsum("nip,ij,nj->p", H[sel], Rinv, e[sel])
        out.append(np.linalg.solve(A + 1e-9 * np.eye(len(b)), b))
    return np.array(out)


def kalman_online(e: np.ndarray, G: np.ndarray, w, R: np.ndarray, P0: np.ndarray, q: float) -> np.ndarray:
    """theta (n, n_par) used by each window: the filter after every non-overlapping
    completed window of its driver up to the window's T."""
    P_len, F = w.P, w.F
    H = G.reshape(len(w), -1, G.shape[-1])
    theta_used = np.zeros((len(w), G.shape[-1]))
    drv = np.array([driver_of(w.event_ids[k]) for k in w.event])
    for d in np.unique(drv):
        idx = np.flatnonzero(drv == d)
        order = idx[np.lexsort((w.start[idx], np.array([w.event_ids[k] for k in w.event[idx]])))]
        th, P = np.zeros(G.shape[-1]), P0.copy()
        pending: list[int] = []  # update windows whose future is not complete yet
        last_piece, last_pick = None, -(10**9)
        for i in order:
            piece, T = w.event[i], w.start[i] + P_len - 1
            if piece != last_piece:  # an earlier piece is all past now
                for j in pending:
                    th, P = _update(th, P, e[j], H[j], R, q, P0)
                pending, last_piece, last_pick = [], piece, -(10**9)
            ready = [j for j in pending if w.start[j] + P_len + F - 1 <= T]
            for j in ready:
                th, P = _update(th, P, e[j], H[j], R, q, P0)
            pending = [j for j in pending if j not in ready]
            theta_used[i] = th
            if w.start[i] >= last_pick + F:
                pending.append(i)
                last_pick = w.start[i]
    return theta_used


def _update(th, P, e, H, R, q, P0):
    P = P + q * P0
    S = H @ P @ H.T + R
    K = np.linalg.solve(S, H @ P).T
    th = th + K @ (e - H @ th)
    return th, (np.eye(len(th)) - K @ H) @ P


def rmse(pred: np.ndarray, w, sel: np.ndarray) -> dict[str, float]:
    true = w.seq[:, w.P :].astype(np.float64)
    out = {}
    for k in STEPS:
        out[f"v_{k * 0.12:.1f}s"] = float(np.sqrt(np.mean((pred[sel, k - 1, 1] - true[sel, k - 1, 0]) ** 2)))
        out[f"h_{k * 0.12:.1f}s"] = float(np.sqrt(np.mean((pred[sel, k - 1, 0] - true[sel, k - 1, 1]) ** 2)))
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="AdapKoopnet-K3")
    ap.add_argument("--q", type=float, nargs="+", default=[0.0, 0.01, 0.1])
    ap.add_argument("--out", default="results/online_variants.json")
    args = ap.parse_args(argv)
    m = load_model(resolve_model(args.model), backend="numpy")
    events = load_events("field", [str(REAL / "openacc_zalazone_human"), str(REAL / "openacc_astazero_human")])
    _, parts, _ = windows_by_split(events, seed=0, stride=2)
    res: dict = {"model": args.model, "rows": {}}
    fits = {}
    for name in ("train", "val", "test"):
        pred, vl = offline(m, parts[name])
        fits[name] = (pred, vl, errors(pred, parts[name]))
    R = np.cov(fits["val"][2].T) + 1e-6 * np.eye(2 * parts["val"].F)
    test = parts["test"]
    site = np.array([test.event_ids[k].split(":")[1][:2] for k in test.event])
    sets = {"OpenACC test": np.ones(len(test), bool), "ZalaZONE test": site == "zz", "AstaZero test": site == "az"}
    res["windows"] = {k: int(v.sum()) for k, v in sets.items()}
    res["rows"]["offline"] = {k: rmse(fits["test"][0], test, v) for k, v in sets.items()}
    for n_par, label in ((1, "kalman_c"), (2, "kalman")):
        Rinv = np.linalg.inv(R)
        thetas = [
            per_driver_ls(fits[s][2], sensitivities(m, fits[s][1], parts[s].F, n_par), parts[s], Rinv)
            for s in ("train", "val")
        ]
        th_all = np.concatenate(thetas)
        P0 = np.diag(np.maximum(th_all.var(axis=0), 1e-8))
        res.setdefault("prior_std", {})[label] = np.sqrt(np.diag(P0)).tolist()
        G = sensitivities(m, fits["test"][1], test.F, n_par)
        for q in args.q:
            th = kalman_online(fits["test"][2], G, test, R, P0, q)
            pred = fits["test"][0].copy()
            pred[:, :, :2] += np.einsum("nkqp,np->nkq", G, th)
            res["rows"][f"{label} q={q:g}"] = {k: rmse(pred, test, v) for k, v in sets.items()}
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=2))
    for row, by_set in res["rows"].items():
        print(f"{row:<18}" + "  ".join(f"{s}: " + " ".join(f"{v:.3f}" for v in r.values()) for s, r in by_set.items()))
    print(f"columns per set: {', '.join(next(iter(res['rows']['offline'].values())))}; windows {res['windows']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
