"""Model specifications without torch: :class:`ModelSpec`, the variant table, the state
layout of the Koopman state, the fixed kinematic rows and the sinusoidal table.

Everything here is plain Python / numpy so that the runtime (loading a shipped model,
running the controller) never imports torch; the torch modules
(:mod:`koopsumo.models.koopnet`, :mod:`koopsumo.models.baselines`) import their specs
from here. The variants (paper Section 3.4, Table 1, plus documented departures):

- ``adaptive``: driving-characteristic block (ITE -> DTI -> DSR -> DCSE) on the
  history; False gives Koopnet (the encoder sees only the current explicit state).
- ``linear_decoder``: bias-free linear C (Eq. 17); False gives the N- variants.
- ``d_model`` / ``d_att`` halved: the S- (small) variant ``S-AdapKoopnet``.
- ``state_in_koopman``: STATE-INCLUSIVE Koopman state (``AdapKoopnet-SI``):
  ``s = [es / es_scale, g]`` with C = [I_3, 0] fixed (see :mod:`koopsumo.models.koopnet`).
- ``kinematic_rows``: PHYSICS-STRUCTURED state (``AdapKoopnet-K``):
  ``s = [h, v, dv, a (physical), g]`` with the h, v, dv rows of A, B fixed.
- ``encoder = "window_mlp"``: the AdapKoopnet-K state and A, B, C with a small MLP on
  the flattened normalised window in place of the attention encoder
  (``AdapKoopnet-KD``, distilled from AdapKoopnet-K; :mod:`koopsumo.models.distill`).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Any

import numpy as np

from koopsumo import F_HORIZON, P_HISTORY

#: input features of one history step, in this order
FEATURES = ("v", "h", "dv", "a", "l")
#: positions of the explicit state es = [h, v, dv] among FEATURES
ES_INDEX = (1, 0, 2)
#: kinematic variant: s[:4] = raw [h, v, dv, a] of the last step
KIN_INDEX = (1, 0, 2, 3)
#: encoders a Koopman spec may name
ENCODERS = ("attention", "window_mlp")


@dataclass
class ModelSpec:
    """Architecture of one model. Dimensions in units of features.

    Attributes:
        kind: "koopman", "mlp" or "lstm".
        d_model: model dimension D (128; S-variant 64).
        d_koop: Koopman state dimension d (defaults to d_model when 0).
        n_heads: attention heads (4). d_att: per-head attention dimension (64).
        d_ffn: FFN hidden width (defaults to 2 * d_model when 0).
        n_scenarios: latent scenarios K (3). ese_layers: tanh layers of the
            explicit-state encoder (3). dropout: 0.2 (ESE), also used in attention.
        adaptive: driving-characteristic block on/off. linear_decoder: C linear or MLP.
        state_in_koopman: s = [es_scaled, g] with C = [I_3, 0] fixed (needs linear_decoder).
        kinematic_rows: s = [h, v, dv, a (physical), g] with the h, v, dv rows of A, B
            fixed to the one-step kinematics (needs state_in_koopman).
        encoder: "attention" (the paper's encoder) or "window_mlp" (a ReLU MLP of
            ``mlp_layers`` layers of width ``d_model`` on the flattened window, then the
            GLU fusion; no scenario recognition).
        mlp_layers: hidden layers of the window MLP.
        P, F: history and horizon [steps].
    """

    kind: str = "koopman"
    d_model: int = 128
    d_koop: int = 0
    n_heads: int = 4
    d_att: int = 64
    d_ffn: int = 0
    n_scenarios: int = 3
    ese_layers: int = 3
    dropout: float = 0.2
    adaptive: bool = True
    linear_decoder: bool = True
    state_in_koopman: bool = False
    kinematic_rows: bool = False
    encoder: str = "attention"
    mlp_layers: int = 2
    P: int = P_HISTORY
    F: int = F_HORIZON

    def resolved(self) -> ModelSpec:
        d = asdict(self)
        d["d_koop"] = self.d_koop or self.d_model
        d["d_ffn"] = self.d_ffn or 2 * self.d_model
        return ModelSpec(**d)

    @classmethod
    def from_card(cls, spec: dict[str, Any]) -> ModelSpec:
        """The spec of a card (older cards lack newer fields: their defaults apply)."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(spec) - known)
        if unknown:
            raise ValueError(f"unknown spec field(s) {', '.join(unknown)}")
        return cls(**spec).resolved()


#: the seven models of paper Table 2 and the documented departures, all from the flags above
VARIANTS: dict[str, ModelSpec] = {
    "AdapKoopnet": ModelSpec(),
    "S-AdapKoopnet": ModelSpec(d_model=64, d_att=32),
    "Koopnet": ModelSpec(adaptive=False),
    "N-AdapKoopnet": ModelSpec(linear_decoder=False),
    "N-Koopnet": ModelSpec(adaptive=False, linear_decoder=False),
    "MLP": ModelSpec(kind="mlp", d_model=256),
    "LSTM": ModelSpec(kind="lstm", d_model=128),
    # not in the paper: state-inclusive Koopman state, C = [I_3, 0] fixed
    "AdapKoopnet-SI": ModelSpec(state_in_koopman=True),
    # not in the paper: physics-structured Koopman state, fixed kinematic rows
    "AdapKoopnet-K": ModelSpec(state_in_koopman=True, kinematic_rows=True),
    # not in the paper: AdapKoopnet-K's state and A, B, C, window-MLP encoder (distilled
    # from AdapKoopnet-K by koopsumo.models.distill; d_model is the MLP width)
    "AdapKoopnet-KD": ModelSpec(
        state_in_koopman=True,
        kinematic_rows=True,
        encoder="window_mlp",
        adaptive=False,
        d_model=128,
        d_koop=128,
        mlp_layers=2,
    ),
}
#: former names still accepted in training configs (renamed for clarity)
ALIASES = {"AdapKoopnet-S": "AdapKoopnet-SI"}


def spec_field(spec: Any, key: str, default: Any = None) -> Any:
    """``spec[key]`` for a card dict or attribute of a ModelSpec."""
    return spec.get(key, default) if isinstance(spec, dict) else getattr(spec, key, default)


def state_index(spec: Any) -> list[int]:
    """Input features copied into s ahead of the GLU features g: [] (paper variants),
    [h, v, dv] (``state_in_koopman``) or [h, v, dv, a] (``kinematic_rows``)."""
    if not spec_field(spec, "state_in_koopman", False):
        return []
    return list(KIN_INDEX) if spec_field(spec, "kinematic_rows", False) else list(ES_INDEX)


def kinematic_rows(d: int, dt: float = 0.12) -> tuple[np.ndarray, np.ndarray]:
    """The fixed h, v, dv rows of the kinematic variant in PHYSICAL units: A (3, d),
    B (3, 1) float64 (state [h, v, dv, a, g...], input v_leader m/s, leader speed held)."""
    A = np.zeros((3, d))
    A[0, 0], A[0, 1] = 1.0, -dt  # h'  = h - dt v + dt v_l
    A[1, 1], A[1, 3] = 1.0, dt  # v'  = v + dt a
    A[2, 1], A[2, 3] = -1.0, -dt  # dv' = -v - dt a + v_l
    B = np.array([[dt], [0.0], [1.0]])
    return A, B


def sinusoidal_encoding(n_pos: int, dim: int) -> np.ndarray:
    """Eq. 8: TE[t, 2i] = sin(t / 10000^(2i/D)), TE[t, 2i+1] = cos(...); (n_pos, dim) float32.

    The one table of every backend (the torch modules copy it into a buffer)."""
    pos = np.arange(n_pos, dtype=np.float32)[:, None]
    i2 = np.arange(0, dim, 2, dtype=np.float32)[None, :]
    ang = pos / np.power(np.float32(10000.0), i2 / np.float32(dim))
    te = np.zeros((n_pos, dim), np.float32)
    te[:, 0::2] = np.sin(ang)
    te[:, 1::2] = np.cos(ang[:, : dim // 2])
    return te


#: card.json note for state-inclusive models (written by training)
STATE_INCLUSIVE_NOTE = (
    "departure from the paper: state-inclusive Koopman state s = [h, v, dv scaled by es_scale, "
    "GLU-fused features (d - 3)], decoder C = [I_3, 0] fixed (not trained; physical C = "
    "[diag(es_scale), 0]), A and B learned and bias-free; loss L_P + L_E (L_C is identically 0). "
    "A standard deep-Koopman choice (state-inclusive observables), made so that the linear "
    "decoder reconstructs h, v, dv exactly and training shapes A, B for the MPC."
)

#: card.json note for the physics-structured (kinematic-rows) model (written by training)
KINEMATIC_NOTE = (
    "departure from the paper: physics-structured Koopman state s = [h, v, dv, a in physical "
    "units (raw last input step, not learned), GLU-fused features (d - 4)]; the rows of A, B "
    "for h, v, dv are FIXED to the exact one-step kinematics with dt = 0.12 s (h' = h + dt (v_l - v), "
    "v' = v + dt a, dv' = v_l - v - dt a, leader speed held), the rows for a and g are learned, "
    "linear and bias-free; C = [I_3, 0] fixed (physical). Loss L_P + L_E (L_C is identically 0). "
    "Made because learned A/B splits were not identifiable from smooth data and gave a "
    "physically wrong leader-speed response for the MPC."
)
