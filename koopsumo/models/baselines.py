"""Baselines of paper Table 2: MLP and LSTM encoder-decoder.

Both get the leader's future speed over the horizon as input, as the Koopman models
do, so that the comparison is fair; both predict es(T + f) = [h, v, dv] (scaled) as
the current es(T) plus a learned increment. Same ``predict``/``loss_terms`` interface
as :class:`koopsumo.models.koopnet.KoopmanNet` (loss: L_P only).
"""

from __future__ import annotations

import torch
from torch import nn

from koopsumo.models.spec import ModelSpec


def es_weights(es_w: torch.Tensor | None, device: torch.device) -> torch.Tensor:
    """(3,) weights of the scaled [h, v, dv] errors: ``es_w``, or all 1 (the paper's loss)."""
    return torch.ones(3, device=device) if es_w is None else es_w.to(device)


def weighted_mse(pred: torch.Tensor, target: torch.Tensor, w: torch.Tensor) -> torch.Tensor:
    """Mean of the squared [h, v, dv] errors (last axis), each weighted by ``w``."""
    return (((pred - target) ** 2) * w).mean()


class _DirectPredictor(nn.Module):
    spec: ModelSpec

    def predict(
        self, xn: torch.Tensor, es0: torch.Tensor, vl: torch.Tensor, scenario_probs: torch.Tensor | None = None
    ) -> torch.Tensor:
        raise NotImplementedError

    def loss_terms(
        self,
        xw: torch.Tensor,
        es_t: torch.Tensor,
        vl: torch.Tensor,
        lc_windows: int | None,
        es_w: torch.Tensor | None = None,
    ) -> dict[str, torch.Tensor]:
        pred = self.predict(xw[:, : self.spec.P], es_t[:, 0], vl)
        return {"L_P": weighted_mse(pred, es_t[:, 1:], es_weights(es_w, xw.device))}


class MlpPredictor(_DirectPredictor):
    """Flattened history (P*5) + leader speeds (F) + es(T) -> 3 ReLU layers -> (F, 3).

    Its output has exactly F steps (``fixed_horizon``); further ahead the evaluator chains
    it (:func:`koopsumo.models.horizon.predict_chained`)."""

    @property
    def fixed_horizon(self) -> int:
        return int(self.spec.F)

    def __init__(self, spec: ModelSpec) -> None:
        super().__init__()
        self.spec = spec = spec.resolved()
        n_in = spec.P * 5 + spec.F + 3
        D = spec.d_model
        self.net = nn.Sequential(
            nn.Linear(n_in, D),
            nn.ReLU(),
            nn.Linear(D, D),
            nn.ReLU(),
            nn.Linear(D, D),
            nn.ReLU(),
            nn.Linear(D, spec.F * 3),
        )

    def predict(
        self, xn: torch.Tensor, es0: torch.Tensor, vl: torch.Tensor, scenario_probs: torch.Tensor | None = None
    ) -> torch.Tensor:
        z = torch.cat([xn.flatten(1), vl, es0], dim=1)
        return es0[:, None, :] + self.net(z).view(-1, self.spec.F, 3)


class LstmEncDec(_DirectPredictor):
    """LSTM encoder over the history; LSTM decoder fed [v_leader(T+f), es(T)] per step."""

    def __init__(self, spec: ModelSpec) -> None:
        super().__init__()
        self.spec = spec = spec.resolved()
        D = spec.d_model
        self.enc = nn.LSTM(5, D, batch_first=True)
        self.dec = nn.LSTM(4, D, batch_first=True)
        self.out = nn.Linear(D, 3)

    def predict(
        self, xn: torch.Tensor, es0: torch.Tensor, vl: torch.Tensor, scenario_probs: torch.Tensor | None = None
    ) -> torch.Tensor:
        _, state = self.enc(xn)
        z = torch.cat([vl.unsqueeze(-1), es0[:, None, :].expand(-1, vl.shape[1], -1)], dim=-1)
        y, _ = self.dec(z, state)
        return es0[:, None, :] + self.out(y)
