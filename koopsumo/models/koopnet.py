"""AdapKoopnet and its variants from one code path (paper Section 3.4, Table 1).

Flags of :class:`ModelSpec` pick the variant:

- ``adaptive``: driving-characteristic block (ITE -> DTI -> DSR -> DCSE) on the
  history; False gives Koopnet (the encoder sees only the current explicit state).
- ``linear_decoder``: bias-free linear C (Eq. 17); False gives the N- variants
  (nonlinear MLP decoder), which cannot drive the MPC.
- ``d_model`` / ``d_att`` halved: the S- variant.
- ``state_in_koopman``: STATE-INCLUSIVE Koopman state (variant ``AdapKoopnet-S``), a
  documented departure from the paper. The Koopman state is
  ``s = [es_scaled(T), g(T)]``: the three explicit states ``[h, v, dv]`` divided by
  ``es_scale`` (exactly the decoder targets), followed by the paper's GLU-fused
  features ``g`` of dimension ``d - 3``. The decoder is fixed to ``C = [I_3, 0]`` (a
  buffer, not trained), so reconstruction is exact and stays linear; A and B stay
  learned and bias-free. This is the standard deep-Koopman choice of including the
  state among the observables (e.g. Lusch et al. 2018; Korda & Mezic 2018, "state-
  inclusive lifting"): the MPC then reads h, v, dv straight from s, and the training
  signal goes entirely into the dynamics (A, B) rather than into a learned C. L_C is
  identically zero for it and is not part of its loss (only L_P and L_E).

All tensors here are normalised (see :mod:`koopsumo.data.windows`): encoder input x by
mean/std, explicit state es = [h, v, dv] and leader speed by scale only. The Koopman
evolution s(t+1) = A s(t) + B v_leader(t) and the decoder es = C s are bias-free.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
from torch import nn

from koopsumo import F_HORIZON, P_HISTORY
from koopsumo.data.windows import ES_INDEX
from koopsumo.models.blocks import (AttentionLayer, CharacteristicExtraction, ExplicitStateEncoder,
                                    GluFusion, InputTemporalEmbedding, ScenarioRecognition)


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
    P: int = P_HISTORY
    F: int = F_HORIZON

    def resolved(self) -> "ModelSpec":
        d = asdict(self)
        d["d_koop"] = self.d_koop or self.d_model
        d["d_ffn"] = self.d_ffn or 2 * self.d_model
        return ModelSpec(**d)


#: the seven models of paper Table 2, all from the flags above
VARIANTS: dict[str, ModelSpec] = {
    "AdapKoopnet": ModelSpec(),
    "S-AdapKoopnet": ModelSpec(d_model=64, d_att=32),
    "Koopnet": ModelSpec(adaptive=False),
    "N-AdapKoopnet": ModelSpec(linear_decoder=False),
    "N-Koopnet": ModelSpec(adaptive=False, linear_decoder=False),
    "MLP": ModelSpec(kind="mlp", d_model=256),
    "LSTM": ModelSpec(kind="lstm", d_model=128),
    # not in the paper: state-inclusive Koopman state, C = [I_3, 0] fixed (see module docstring)
    "AdapKoopnet-S": ModelSpec(state_in_koopman=True),
}


#: card.json note for state-inclusive models (written by training)
STATE_INCLUSIVE_NOTE = (
    "departure from the paper: state-inclusive Koopman state s = [h, v, dv scaled by es_scale, "
    "GLU-fused features (d - 3)], decoder C = [I_3, 0] fixed (not trained; physical C = "
    "[diag(es_scale), 0]), A and B learned and bias-free; loss L_P + L_E (L_C is identically 0). "
    "A standard deep-Koopman choice (state-inclusive observables), made so that the linear "
    "decoder reconstructs h, v, dv exactly and training shapes A, B for the MPC.")


class FixedSelector(nn.Module):
    """The fixed decoder C = [I_3, 0] (a persistent buffer ``weight`` (3, d), not trained)."""

    def __init__(self, d: int) -> None:
        super().__init__()
        self.register_buffer("weight", torch.eye(3, d))

    def forward(self, s: torch.Tensor) -> torch.Tensor:
        return s[..., :3]


class KoopmanNet(nn.Module):
    """Encoder -> Koopman evolution (A, B) -> decoder (C or MLP)."""

    def __init__(self, spec: ModelSpec) -> None:
        super().__init__()
        self.spec = spec = spec.resolved()
        D, d = spec.d_model, spec.d_koop
        if spec.adaptive:
            self.ite = InputTemporalEmbedding(5, D, spec.P)
            self.dti = AttentionLayer(D, spec.n_heads, spec.d_att, spec.d_ffn, 0.0)
            self.dsr = ScenarioRecognition(D, spec.n_heads, spec.d_att, spec.d_ffn, 0.0,
                                           spec.P, spec.n_scenarios)
            self.dcse = CharacteristicExtraction(D, spec.n_scenarios)
        self.ese = ExplicitStateEncoder(3, D, spec.ese_layers, spec.dropout)
        self.state_in = bool(spec.state_in_koopman)
        if self.state_in:
            if not spec.linear_decoder or d <= 3:
                raise ValueError("state_in_koopman needs linear_decoder=True and d_koop > 3")
            # es_scaled = xn[es] * es_in_w + es_in_b = es_raw / es_scale; set from the
            # Normalizer by set_normalization() before training, then saved with the weights
            self.register_buffer("es_in_w", torch.ones(3))
            self.register_buffer("es_in_b", torch.zeros(3))
        self.fuse = GluFusion(2 * D if spec.adaptive else D, d - 3 if self.state_in else d)
        self.A = nn.Linear(d, d, bias=False)
        self.B = nn.Linear(1, d, bias=False)
        with torch.no_grad():  # start near a stable identity so long rollouts stay bounded
            self.A.weight.copy_(0.98 * torch.eye(d) + 0.01 * torch.randn(d, d) / d ** 0.5)
        if self.state_in:
            self.C = FixedSelector(d)
        elif spec.linear_decoder:
            self.C = nn.Linear(d, 3, bias=False)
        else:
            self.dec = nn.Sequential(nn.Linear(d, D), nn.ReLU(), nn.Linear(D, D), nn.ReLU(), nn.Linear(D, 3))

    def set_normalization(self, x_mean, x_std, es_scale) -> None:
        """State-inclusive only: the map from normalised input es to es / es_scale."""
        if not self.state_in:
            return
        idx = list(ES_INDEX)
        mean = torch.as_tensor(x_mean, dtype=torch.float64)[idx]
        std = torch.as_tensor(x_std, dtype=torch.float64)[idx]
        scale = torch.as_tensor(es_scale, dtype=torch.float64)
        with torch.no_grad():
            self.es_in_w.copy_((std / scale).float())
            self.es_in_b.copy_((mean / scale).float())

    def _with_state(self, xn: torch.Tensor, g: torch.Tensor) -> torch.Tensor:
        if not self.state_in:
            return g
        es = xn[:, -1, list(ES_INDEX)] * self.es_in_w + self.es_in_b
        return torch.cat([es, g], dim=-1)

    def encode(self, xn: torch.Tensor, scenario_probs: torch.Tensor | None = None
               ) -> tuple[torch.Tensor, torch.Tensor | None]:
        """Koopman state from one history window.

        Args:
            xn: (n, P, 5) normalised history [v, h, dv, a, l], oldest first.
            scenario_probs: (n, K) or (K,) to force the scenario mix (Fig. 8); None: DSR.
        Returns:
            s (n, d), scenario probabilities (n, K) (None for Koopnet).
        """
        es_enc = self.ese(xn[:, -1, list(ES_INDEX)])
        if not self.spec.adaptive:
            return self._with_state(xn, self.fuse(es_enc)), None
        h = self.dti(self.ite(xn))
        probs, h_tc = self.dsr(h)
        if scenario_probs is not None:
            probs = scenario_probs.to(h).expand_as(probs)
        dc, _ = self.dcse(h_tc, probs)
        return self._with_state(xn, self.fuse(torch.cat([dc, es_enc], dim=-1))), probs

    def decode(self, s: torch.Tensor) -> torch.Tensor:
        """(..., d) -> (..., 3) scaled es = [h, v, dv]."""
        return self.C(s) if self.spec.linear_decoder else self.dec(s)

    def rollout(self, s0: torch.Tensor, vl: torch.Tensor) -> torch.Tensor:
        """s(T+f) for f = 1..F from s0 (n, d) and scaled leader speeds vl (n, F). -> (n, F, d)."""
        out, s = [], s0
        for f in range(vl.shape[1]):
            s = self.A(s) + self.B(vl[:, f:f + 1])
            out.append(s)
        return torch.stack(out, dim=1)

    def predict(self, xn: torch.Tensor, es0: torch.Tensor, vl: torch.Tensor,
                scenario_probs: torch.Tensor | None = None) -> torch.Tensor:
        """Scaled es predictions (n, F, 3) from the history window ending at T."""
        s0, _ = self.encode(xn, scenario_probs)
        return self.decode(self.rollout(s0, vl))

    def loss_terms(self, xw: torch.Tensor, es_t: torch.Tensor, vl: torch.Tensor,
                   lc_windows: int | None) -> dict[str, torch.Tensor]:
        """L_C, L_P, L_E (Eq. 18-20) for a batch.

        Args:
            xw: (n, P + F, 5) normalised steps; the F + 1 sliding windows come from it.
            es_t: (n, F + 1, 3) scaled true es(T + f), f = 0..F.
            vl: (n, F) scaled leader speeds v_leader(T + f), f = 0..F-1.
            lc_windows: encode only windows f = 0, F and this many others drawn at
                random (an unbiased estimate of L_C at a fraction of the cost); None: all.
        """
        P, F = self.spec.P, vl.shape[1]
        wins = xw.unfold(1, P, 1).permute(0, 1, 3, 2)  # (n, F + 1, P, 5)
        if self.state_in:  # no L_C: only s(T) (rollout start) and s(T + F) (L_E) are needed
            fs = torch.tensor([0, F])
        elif lc_windows is None or lc_windows >= F - 1:
            fs = torch.arange(F + 1)
        else:
            mid = torch.randperm(F - 1)[:lc_windows] + 1
            fs = torch.cat([torch.tensor([0]), mid.sort().values, torch.tensor([F])])
        n = xw.shape[0]
        s_all, _ = self.encode(wins[:, fs].reshape(n * len(fs), P, 5))
        s_all = s_all.view(n, len(fs), -1)
        s_pred = self.rollout(s_all[:, 0], vl)
        l_p = ((self.decode(s_pred) - es_t[:, 1:]) ** 2).mean()
        l_e = ((s_pred[:, -1] - s_all[:, -1]) ** 2).mean()
        if self.state_in:  # C = [I, 0] and s[:3] = es(T): L_C is identically 0
            return {"L_P": l_p, "L_E": l_e}
        l_c = ((self.decode(s_all) - es_t[:, fs]) ** 2).mean()
        return {"L_C": l_c, "L_P": l_p, "L_E": l_e}


def build_model(spec: ModelSpec) -> nn.Module:
    """The torch module for a spec (Koopman family or a baseline)."""
    from koopsumo.models.baselines import LstmEncDec, MlpPredictor

    kinds = {"koopman": KoopmanNet, "mlp": MlpPredictor, "lstm": LstmEncDec}
    return kinds[spec.kind](spec)
