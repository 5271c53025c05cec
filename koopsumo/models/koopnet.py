"""AdapKoopnet and its variants from one code path (paper Section 3.4, Table 1).

Flags of :class:`ModelSpec` pick the variant:

- ``adaptive``: driving-characteristic block (ITE -> DTI -> DSR -> DCSE) on the
  history; False gives Koopnet (the encoder sees only the current explicit state).
- ``linear_decoder``: bias-free linear C (Eq. 17); False gives the N- variants
  (nonlinear MLP decoder), which cannot drive the MPC.
- ``d_model`` / ``d_att`` halved: the S- (small) variant ``S-AdapKoopnet``.
- ``state_in_koopman``: STATE-INCLUSIVE Koopman state (variant ``AdapKoopnet-SI``, formerly ``AdapKoopnet-S``), a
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
- ``kinematic_rows`` (needs ``state_in_koopman``): PHYSICS-STRUCTURED Koopman state
  (variant ``AdapKoopnet-K``), a further documented departure from the paper. Learned
  A/B splits were not identifiable from smooth car-following data (v_leader ~ v + dv),
  so the input response came out physically wrong. Here ``s = [h, v, dv, a, g]`` with
  the first four the RAW physical values of the last history step (h m, v m/s, dv m/s,
  a m/s^2; copied from the input, not learned) and ``g`` the paper's GLU features
  (dimension ``d - 4``). The rows of A, B for h, v, dv are FIXED buffers (not trained),
  the exact kinematics over one step dt = 0.12 s with the leader speed held::

      h'  = h + dt (v_l - v)      v'  = v + dt a      dv' = v_l - v - dt a

  The rows for a and g stay learned, linear and bias-free. C decodes h, v, dv: physical
  C = [I_3, 0] (internally [diag(1 / es_scale), 0], since the loss works on scaled es).
  The net's input is the scaled leader speed, so its fixed B rows hold
  ``[dt, 0, 1] * vl_scale``; export folds that back to exactly ``[dt, 0, 1]`` (and writes
  the fixed rows exactly in float64). Loss L_P + L_E; L_E divides the four physical
  entries by their scales (es_scale, std of a) so that no unit dominates.

- ``encoder="window_mlp"``: the encoder is a ReLU MLP on the flattened window
  (:class:`~koopsumo.models.blocks.WindowMlp`) feeding the GLU fusion; variant
  ``AdapKoopnet-KD``, AdapKoopnet-K's state and A, B, C with this encoder, distilled by
  :mod:`koopsumo.models.distill`.

Module sizes and names come from :func:`koopsumo.models.layout.encoder_layout`; the
specs live in :mod:`koopsumo.models.spec` (no torch).

All tensors here are normalised (see :mod:`koopsumo.data.windows`): encoder input x by
mean/std, explicit state es = [h, v, dv] and leader speed by scale only. The Koopman
evolution s(t+1) = A s(t) + B v_leader(t) and the decoder es = C s are bias-free.
"""

from __future__ import annotations

import torch
from torch import nn

from koopsumo import DT
from koopsumo.models.baselines import LstmEncDec, MlpPredictor, es_weights, weighted_mse
from koopsumo.models.blocks import (
    AttentionLayer,
    CharacteristicExtraction,
    ExplicitStateEncoder,
    GluFusion,
    InputTemporalEmbedding,
    ScenarioRecognition,
    WindowMlp,
)
from koopsumo.models.layout import encoder_layout
from koopsumo.models.spec import ES_INDEX, ModelSpec, kinematic_rows


class RowFixedLinear(nn.Module):
    """Bias-free linear map whose first rows are a fixed buffer ``fixed`` and the rest
    a parameter ``free``; ``weight`` is their concatenation (as nn.Linear's)."""

    bias = None
    fixed: torch.Tensor  # a buffer (register_buffer)

    def __init__(self, d_in: int, d_out: int, n_fixed: int) -> None:
        super().__init__()
        self.register_buffer("fixed", torch.zeros(n_fixed, d_in))
        self.free = nn.Parameter(torch.empty(d_out - n_fixed, d_in).uniform_(-(d_in**-0.5), d_in**-0.5))

    @property
    def weight(self) -> torch.Tensor:
        return torch.cat([self.fixed, self.free], dim=0)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return nn.functional.linear(x, self.weight)


class FixedSelector(nn.Module):
    """The fixed decoder C = [I_3, 0] (a persistent buffer ``weight`` (3, d), not trained)."""

    weight: torch.Tensor  # a buffer (register_buffer)

    def __init__(self, d: int) -> None:
        super().__init__()
        self.register_buffer("weight", torch.eye(3, d))

    def forward(self, s: torch.Tensor) -> torch.Tensor:
        return s[..., :3]


class ScaledSelector(FixedSelector):
    """Kinematic variant's fixed decoder: s[:3] physical -> es / es_scale; ``weight``
    (3, d) = [diag(1 / es_scale), 0], set by ``set_normalization``."""

    def forward(self, s: torch.Tensor) -> torch.Tensor:
        return s[..., :3] * self.weight.diagonal()


class KoopmanNet(nn.Module):
    """Encoder -> Koopman evolution (A, B) -> decoder (C or MLP)."""

    # the buffers (register_buffer) and the variant-dependent layers, as a type checker sees them
    es_in_w: torch.Tensor
    es_in_b: torch.Tensor
    le_w: torch.Tensor
    A: RowFixedLinear | nn.Linear
    B: RowFixedLinear | nn.Linear
    C: FixedSelector | nn.Linear

    def __init__(self, spec: ModelSpec) -> None:
        super().__init__()
        self.spec = spec = spec.resolved()
        self.state_in = bool(spec.state_in_koopman)
        self.kinematic = bool(spec.kinematic_rows)
        if self.kinematic and not self.state_in:
            raise ValueError("kinematic_rows needs state_in_koopman=True")
        if self.state_in and (not spec.linear_decoder or spec.d_koop <= len(ES_INDEX) + self.kinematic):
            raise ValueError(
                f"state_in_koopman needs linear_decoder=True and d_koop > {len(ES_INDEX) + self.kinematic}"
            )
        self._build_encoder(encoder_layout(spec), spec.dropout)
        d = spec.d_koop
        if self.kinematic:
            self.A = a_lin = RowFixedLinear(d, d, 3)
            self.B = b_lin = RowFixedLinear(1, d, 3)
            a_fix, b_fix = kinematic_rows(d, DT)
            with torch.no_grad():
                a_lin.fixed.copy_(torch.from_numpy(a_fix).float())
                b_lin.fixed.copy_(torch.from_numpy(b_fix).float())  # x vl_scale in set_normalization
                a_lin.free.copy_(0.98 * torch.eye(d)[3:] + 0.01 * torch.randn(d - 3, d) / d**0.5)
            # L_E weights: 1 / [es_scale, std(a)] on the physical entries, 1 on g
            self.register_buffer("le_w", torch.ones(d))
        else:
            self.A = nn.Linear(d, d, bias=False)
            self.B = nn.Linear(1, d, bias=False)
            with torch.no_grad():  # start near a stable identity so long rollouts stay bounded
                self.A.weight.copy_(0.98 * torch.eye(d) + 0.01 * torch.randn(d, d) / d**0.5)
        if self.kinematic:
            self.C = ScaledSelector(d)
        elif self.state_in:
            self.C = FixedSelector(d)
        elif spec.linear_decoder:
            self.C = nn.Linear(d, 3, bias=False)
        else:
            D = spec.d_model
            self.dec = nn.Sequential(nn.Linear(d, D), nn.ReLU(), nn.Linear(D, D), nn.ReLU(), nn.Linear(D, 3))

    def _build_encoder(self, lay, dropout: float) -> None:
        """The encoder modules, sized and named by the layout (:mod:`koopsumo.models.layout`)."""
        self.layout = lay
        self.state_idx = lay.state_idx
        if lay.encoder == "window_mlp":
            self.wmlp = WindowMlp([(b.n_in, b.n_out) for b in lay.wmlp])
        else:
            self.ese = ExplicitStateEncoder(lay.ese[0].n_in, lay.d_model, len(lay.ese) - 1, dropout)
        if lay.adaptive:
            dti, dsr = lay.attention
            self.ite = InputTemporalEmbedding(lay.ite.n_in, lay.d_model, lay.P)
            self.dti = AttentionLayer(dti.d_model, dti.n_heads, dti.d_att, dti.d_ffn, 0.0)
            self.dsr = ScenarioRecognition(
                dsr.d_model, dsr.n_heads, dsr.d_att, dsr.d_ffn, 0.0, lay.P, lay.dsr_head.n_out
            )
            self.dcse = CharacteristicExtraction(lay.d_model, lay.dcse_wfc.shape[1])
        if lay.es_in:
            # es_scaled = xn[es] * es_in_w + es_in_b = es_raw / es_scale (kinematic: the raw
            # [h, v, dv, a]); set from the Normalizer by set_normalization() before
            # training, then saved with the weights
            self.register_buffer("es_in_w", torch.ones(lay.es_in[0].shape))
            self.register_buffer("es_in_b", torch.zeros(lay.es_in[1].shape))
        self.fuse = GluFusion(lay.fuse.n_in, lay.fuse.n_out // 2)

    def set_normalization(self, x_mean, x_std, es_scale, vl_scale: float = 1.0) -> None:
        """State-inclusive only: the map from normalised input es to es / es_scale.

        Kinematic variant: the map to the raw [h, v, dv, a], C = [diag(1 / es_scale), 0],
        fixed B rows [dt, 0, 1] * vl_scale (the net's input is v_leader / vl_scale)."""
        if not self.state_in:
            return
        idx = list(self.state_idx)
        mean = torch.as_tensor(x_mean, dtype=torch.float64)[idx]
        std = torch.as_tensor(x_std, dtype=torch.float64)[idx]
        scale = torch.as_tensor(es_scale, dtype=torch.float64)
        with torch.no_grad():
            if not self.kinematic:
                self.es_in_w.copy_((std / scale).float())
                self.es_in_b.copy_((mean / scale).float())
                return
            self.es_in_w.copy_(std.float())
            self.es_in_b.copy_(mean.float())
            self.C.weight.zero_()
            self.C.weight[:, :3].copy_(torch.diag(1.0 / scale).float())
            _, b_fix = kinematic_rows(self.spec.d_koop, DT)
            assert isinstance(self.B, RowFixedLinear)  # the kinematic variant's B
            self.B.fixed.copy_((torch.from_numpy(b_fix) * float(vl_scale)).float())
            self.le_w.fill_(1.0)
            self.le_w[:3].copy_((1.0 / scale).float())
            self.le_w[3] = float(1.0 / max(float(std[3]), 1e-2))

    def _with_state(self, xn: torch.Tensor, g: torch.Tensor) -> torch.Tensor:
        if not self.state_in:
            return g
        es = xn[:, -1, list(self.state_idx)] * self.es_in_w + self.es_in_b
        return torch.cat([es, g], dim=-1)

    def encode(
        self, xn: torch.Tensor, scenario_probs: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor | None]:
        """Koopman state from one history window.

        Args:
            xn: (n, P, 5) normalised history [v, h, dv, a, l], oldest first.
            scenario_probs: (n, K) or (K,) to force the scenario mix (Fig. 8); None: DSR.
        Returns:
            s (n, d), scenario probabilities (n, K) (None for Koopnet).
        """
        if self.layout.encoder == "window_mlp":
            return self._with_state(xn, self.fuse(self.wmlp(xn))), None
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
            s = self.A(s) + self.B(vl[:, f : f + 1])
            out.append(s)
        return torch.stack(out, dim=1)

    def predict(
        self, xn: torch.Tensor, es0: torch.Tensor, vl: torch.Tensor, scenario_probs: torch.Tensor | None = None
    ) -> torch.Tensor:
        """Scaled es predictions (n, F, 3) from the history window ending at T."""
        s0, _ = self.encode(xn, scenario_probs)
        return self.decode(self.rollout(s0, vl))

    def spectral_excess(self, rho: float) -> torch.Tensor:
        """sum of relu(|eig(A)| - rho)^2: 0 when every eigenvalue of A lies within rho."""
        return (torch.relu(torch.linalg.eigvals(self.A.weight).abs() - rho) ** 2).sum()

    def loss_terms(
        self,
        xw: torch.Tensor,
        es_t: torch.Tensor,
        vl: torch.Tensor,
        lc_windows: int | None,
        es_w: torch.Tensor | None = None,
    ) -> dict[str, torch.Tensor]:
        """L_C, L_P, L_E (Eq. 18-20) for a batch.

        Args:
            xw: (n, P + F, 5) normalised steps; the F + 1 sliding windows come from it.
            es_t: (n, F + 1, 3) scaled true es(T + f), f = 0..F.
            vl: (n, F) scaled leader speeds v_leader(T + f), f = 0..F-1.
            lc_windows: encode only windows f = 0, F and this many others drawn at
                random (an unbiased estimate of L_C at a fraction of the cost); None: all.
            es_w: (3,) weights of the scaled [h, v, dv] errors in L_P and L_C (and of the
                state-inclusive entries h, v, dv of L_E); None: all 1 (the paper's loss).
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
        w = es_weights(es_w, xw.device)
        l_p = weighted_mse(self.decode(s_pred), es_t[:, 1:], w)
        e = s_pred[:, -1] - s_all[:, -1]
        if self.kinematic:  # physical h, v, dv, a -> scaled, so that no unit dominates
            e = e * self.le_w
        e2 = e**2
        if self.state_in and es_w is not None:  # s[:3] are h, v, dv: the same weights
            e2 = torch.cat([e2[:, :3] * w, e2[:, 3:]], dim=-1)
        l_e = e2.mean()
        if self.state_in:  # C = [I, 0] and s[:3] = es(T): L_C is identically 0
            return {"L_P": l_p, "L_E": l_e}
        l_c = weighted_mse(self.decode(s_all), es_t[:, fs], w)
        return {"L_C": l_c, "L_P": l_p, "L_E": l_e}


#: the torch modules a spec builds (each has ``predict`` and ``loss_terms``)
TorchPredictor = KoopmanNet | MlpPredictor | LstmEncDec


def build_model(spec: ModelSpec) -> TorchPredictor:
    """The torch module for a spec (Koopman family or a baseline)."""
    kinds: dict[str, type[KoopmanNet] | type[MlpPredictor] | type[LstmEncDec]] = {
        "koopman": KoopmanNet,
        "mlp": MlpPredictor,
        "lstm": LstmEncDec,
    }
    return kinds[spec.kind](spec)
