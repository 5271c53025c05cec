"""Building blocks of AdapKoopnet (paper Section 3.4, Eq. 8-15).

Shapes: n batch, L tokens (= P history steps), D model dimension, H heads,
d_att per-head attention dimension, K latent scenarios.
"""

from __future__ import annotations

import math

import torch
from torch import nn

from koopsumo.models import spec


def sinusoidal_encoding(n_pos: int, dim: int) -> torch.Tensor:
    """Eq. 8 as a tensor (n_pos, dim): the table of :func:`koopsumo.models.spec.sinusoidal_encoding`."""
    return torch.from_numpy(spec.sinusoidal_encoding(n_pos, dim))


class InputTemporalEmbedding(nn.Module):
    """ITE (Eq. 9): ReLU(W x + b) + TE, per history step. (n, L, 5) -> (n, L, D)."""

    def __init__(self, n_in: int, d_model: int, n_pos: int) -> None:
        super().__init__()
        self.lin = nn.Linear(n_in, d_model)
        self.te: torch.Tensor  # a buffer
        self.register_buffer("te", sinusoidal_encoding(n_pos + 1, d_model), persistent=False)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return torch.relu(self.lin(x)) + self.te[: x.shape[1]]


class AttentionLayer(nn.Module):
    """Multi-head self-attention + FFN, each with residual and LayerNorm (Eq. 10-11).

    (n, L, D) -> (n, L, D). Per-head Q, K, V projections of width d_att.
    """

    def __init__(self, d_model: int, n_heads: int, d_att: int, d_ffn: int, dropout: float) -> None:
        super().__init__()
        self.h, self.da = n_heads, d_att
        self.qkv = nn.Linear(d_model, 3 * n_heads * d_att)
        self.out = nn.Linear(n_heads * d_att, d_model)
        self.ln1 = nn.LayerNorm(d_model)
        self.ffn1 = nn.Linear(d_model, d_ffn)
        self.ffn2 = nn.Linear(d_ffn, d_model)
        self.ln2 = nn.LayerNorm(d_model)
        self.drop = nn.Dropout(dropout)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        n, L, _ = x.shape
        q, k, v = self.qkv(x).view(n, L, 3, self.h, self.da).permute(2, 0, 3, 1, 4).unbind(0)
        att = torch.softmax(q @ k.transpose(-1, -2) / math.sqrt(self.da), dim=-1)
        y = (att @ v).transpose(1, 2).reshape(n, L, self.h * self.da)
        x = self.ln1(self.drop(self.out(y)) + x)
        return self.ln2(self.drop(self.ffn2(torch.relu(self.ffn1(x)))) + x)


class ScenarioRecognition(nn.Module):
    """DSR (Eq. 12-13): special token attends to the context; softmax over K scenarios.

    The special token is the sinusoidal code of position P (Eq. 8) plus a learnable
    offset (initialised at zero). Returns (probs (n, K), context H_TC (n, L, D)).
    """

    def __init__(
        self, d_model: int, n_heads: int, d_att: int, d_ffn: int, dropout: float, n_pos: int, n_scenarios: int
    ) -> None:
        super().__init__()
        self.se_fixed: torch.Tensor  # a buffer
        self.register_buffer("se_fixed", sinusoidal_encoding(n_pos + 1, d_model)[n_pos], persistent=False)
        self.se = nn.Parameter(torch.zeros(d_model))
        self.layer = AttentionLayer(d_model, n_heads, d_att, d_ffn, dropout)
        self.head = nn.Linear(d_model, n_scenarios)

    def forward(self, h: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        tok = (self.se_fixed + self.se).expand(h.shape[0], 1, -1)
        z = self.layer(torch.cat([tok, h], dim=1))
        return torch.softmax(self.head(z[:, 0]), dim=-1), z[:, 1:]


class CharacteristicExtraction(nn.Module):
    """DCSE (Eq. 14): dc = softmax(H_TC W_fc p)^T H_TC. (n, L, D), (n, K) -> (n, D).

    W_fc (D, K) holds one learnable feature-weight vector per scenario; p are the
    scenario probabilities (from DSR, or forced by the user). Also returns the
    temporal weights (n, L) for plots (Fig. 7).
    """

    def __init__(self, d_model: int, n_scenarios: int) -> None:
        super().__init__()
        self.w_fc = nn.Parameter(torch.randn(d_model, n_scenarios) / math.sqrt(d_model))

    def forward(self, h_tc: torch.Tensor, probs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        score = (h_tc @ self.w_fc) @ probs.unsqueeze(-1)  # (n, L, 1)
        w = torch.softmax(score.squeeze(-1), dim=-1)
        return (w.unsqueeze(-1) * h_tc).sum(dim=1), w


class ExplicitStateEncoder(nn.Module):
    """ReLU embedding then a 3-layer tanh MLP with dropout (Table 1). (n, 3) -> (n, D)."""

    def __init__(self, n_in: int, d_model: int, n_layers: int, dropout: float) -> None:
        super().__init__()
        layers: list[nn.Module] = [nn.Linear(n_in, d_model), nn.ReLU()]
        for _ in range(n_layers):
            layers += [nn.Linear(d_model, d_model), nn.Tanh(), nn.Dropout(dropout)]
        self.net = nn.Sequential(*layers)

    def forward(self, es: torch.Tensor) -> torch.Tensor:
        return self.net(es)


class GluFusion(nn.Module):
    """GLU fusion gate (Eq. 15): s = (W1 z) * sigmoid(W2 z), z = concat(inputs). -> (n, d)."""

    def __init__(self, n_in: int, d_koop: int) -> None:
        super().__init__()
        self.lin = nn.Linear(n_in, 2 * d_koop)

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        a, g = self.lin(z).chunk(2, dim=-1)
        return a * torch.sigmoid(g)


class WindowMlp(nn.ModuleList):
    """ReLU MLP on the flattened window (window-MLP encoder): (n, P, 5) -> (n, D).

    ``sizes``: (n_in, n_out) per layer, the first n_in = P * 5; names ``wmlp.<i>``."""

    def __init__(self, sizes: list[tuple[int, int]]) -> None:
        super().__init__(nn.Linear(a, b) for a, b in sizes)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        z = x.flatten(1)
        for lin in self:
            z = torch.relu(lin(z))
        return z
