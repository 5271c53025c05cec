"""The largest eigenvalue magnitude of an exported Koopman model's A (issue #28 item 2).

    python experiments/koopman_spectrum.py trained_models/AdapKoopnet-K3 [MORE ...]

Prints per model: rho = max |eig(A)| (A in float64, physical units, as the MPC uses it),
the number of eigenvalues beyond 1, and rho^50 (the free response's largest growth over
50 steps = 6 s). A model without a linear A is refused with a one-line error (exit 2).
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from koopsumo.errors import KoopsumoError
from koopsumo.models.loader import load_model
from koopsumo.models.lookup import resolve_model


def spectrum(folder: str) -> tuple[float, int]:
    """(max |eig(A)|, count of |eig(A)| > 1) of the model in ``folder``."""
    lam = np.abs(np.linalg.eigvals(np.asarray(load_model(resolve_model(folder)).A, dtype=np.float64)))
    return float(lam.max()), int((lam > 1.0).sum())


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="+", help="model folders (or shipped names)")
    args = ap.parse_args(argv)
    print(f"{'model':<32} {'rho(A)':>8} {'n>1':>4} {'rho^50':>8}")
    for name in args.models:
        try:
            rho, n_above = spectrum(name)
        except KoopsumoError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        print(f"{name:<32} {rho:8.4f} {n_above:4d} {rho**50:8.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
