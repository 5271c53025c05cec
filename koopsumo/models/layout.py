"""The encoder's structure, declared once (no torch): every layer with its tensor names
and shapes, in the order the forward pass uses them.

The torch module (:class:`koopsumo.models.koopnet.KoopmanNet`), the numpy encoder
(:mod:`koopsumo.models.numpy_encoder`) and the fused torch encoder
(:mod:`koopsumo.models.fast_encoder`) all take their tensors through an
:class:`EncoderLayout`; tests walk the layout against each of them (every declared
tensor present in the torch state dict with its shape, nothing undeclared used).

Blocks (paper Section 3.4; D = d_model, H heads of width da, FFN width Fh, K scenarios,
k state entries copied from the input, d Koopman dimension):

- ``ese``: Dense(3 -> D, relu), then ``ese_layers`` x Dense(D -> D, tanh);
- attention encoder only: ``ite`` Dense(5 -> D, relu) + TE; two :class:`Attention`
  layers ``dti`` and ``dsr.layer``; the special-token offset ``dsr.se`` (D,); the
  scenario head ``dsr.head`` Dense(D -> K, softmax); ``dcse.w_fc`` (D, K);
- window-MLP encoder only: ``wmlp.<i>`` Dense(P 5 -> D, relu) x ``mlp_layers``;
- ``fuse`` Dense(n_in -> 2 (d - k)), GLU;
- state-inclusive only: ``es_in_w``, ``es_in_b`` (k,).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from koopsumo.errors import DataError
from koopsumo.models.spec import ENCODERS, spec_field, state_index


@dataclass(frozen=True)
class Dense:
    """A Linear layer ``y = act(x W^T + b)``; torch names ``<name>.weight`` (n_out, n_in), ``<name>.bias``."""

    name: str
    n_in: int
    n_out: int
    act: str = "none"  #: none, relu, tanh, softmax or glu

    def tensors(self) -> dict[str, tuple[int, ...]]:
        return {f"{self.name}.weight": (self.n_out, self.n_in), f"{self.name}.bias": (self.n_out,)}


@dataclass(frozen=True)
class Norm:
    """LayerNorm over the last axis; ``<name>.weight``, ``<name>.bias`` (dim,)."""

    name: str
    dim: int

    def tensors(self) -> dict[str, tuple[int, ...]]:
        return {f"{self.name}.weight": (self.dim,), f"{self.name}.bias": (self.dim,)}


@dataclass(frozen=True)
class Tensor:
    """A bare parameter or buffer."""

    name: str
    shape: tuple[int, ...]

    def tensors(self) -> dict[str, tuple[int, ...]]:
        return {self.name: self.shape}


@dataclass(frozen=True)
class Attention:
    """Multi-head self-attention + FFN, residual + LayerNorm each (Eq. 10-11)."""

    name: str
    d_model: int
    n_heads: int
    d_att: int
    d_ffn: int

    @property
    def qkv(self) -> Dense:
        return Dense(f"{self.name}.qkv", self.d_model, 3 * self.n_heads * self.d_att)

    @property
    def out(self) -> Dense:
        return Dense(f"{self.name}.out", self.n_heads * self.d_att, self.d_model)

    @property
    def ln1(self) -> Norm:
        return Norm(f"{self.name}.ln1", self.d_model)

    @property
    def ffn1(self) -> Dense:
        return Dense(f"{self.name}.ffn1", self.d_model, self.d_ffn, "relu")

    @property
    def ffn2(self) -> Dense:
        return Dense(f"{self.name}.ffn2", self.d_ffn, self.d_model)

    @property
    def ln2(self) -> Norm:
        return Norm(f"{self.name}.ln2", self.d_model)

    def parts(self) -> tuple[Any, ...]:
        return (self.qkv, self.out, self.ln1, self.ffn1, self.ffn2, self.ln2)

    def tensors(self) -> dict[str, tuple[int, ...]]:
        out: dict[str, tuple[int, ...]] = {}
        for p in self.parts():
            out.update(p.tensors())
        return out


@dataclass(frozen=True)
class EncoderLayout:
    """All encoder blocks of one (resolved) Koopman spec; see the module docstring."""

    encoder: str
    P: int
    d_model: int
    d_koop: int
    state_idx: tuple[int, ...]
    ese: tuple[Dense, ...]
    fuse: Dense
    ite: Dense | None = None
    attention: tuple[Attention, ...] = ()
    dsr_se: Tensor | None = None
    dsr_head: Dense | None = None
    dcse_wfc: Tensor | None = None
    wmlp: tuple[Dense, ...] = ()
    es_in: tuple[Tensor, ...] = field(default=())

    @property
    def adaptive(self) -> bool:
        return self.encoder == "attention" and self.ite is not None

    def adaptive_blocks(self) -> tuple[Dense, Tensor, Dense, Tensor]:
        """(ite, dsr_se, dsr_head, dcse_wfc) of an adaptive encoder, where all are set."""
        ite, se, head, wfc = self.ite, self.dsr_se, self.dsr_head, self.dcse_wfc
        assert ite is not None and se is not None and head is not None and wfc is not None, "not adaptive"
        return ite, se, head, wfc

    def blocks(self) -> Iterator[Any]:
        yield from self.ese
        for b in (self.ite, *self.attention, self.dsr_se, self.dsr_head, self.dcse_wfc):
            if b is not None:
                yield b
        yield from self.wmlp
        yield self.fuse
        yield from self.es_in

    def tensors(self) -> dict[str, tuple[int, ...]]:
        """Every tensor name -> shape the encoder reads."""
        out: dict[str, tuple[int, ...]] = {}
        for b in self.blocks():
            out.update(b.tensors())
        return out

    def check(self, weights: dict[str, Any], who: str = "model weights") -> None:
        """DataError naming the first tensor that is missing or has the wrong shape."""
        for name, shape in self.tensors().items():
            if name not in weights:
                raise DataError(f"{who}: tensor {name!r} missing (encoder d_model={self.d_model}, d={self.d_koop})")
            if tuple(np.shape(weights[name])) != shape:
                raise DataError(f"{who}: {name!r} has shape {tuple(np.shape(weights[name]))}, card dims need {shape}")


def encoder_layout(spec: Any) -> EncoderLayout:
    """The layout of a resolved spec (a ModelSpec or a card's ``spec`` dict)."""
    g = lambda k: spec_field(spec, k)  # noqa: E731
    D, d, P = int(g("d_model")), int(g("d_koop")), int(g("P"))
    encoder = spec_field(spec, "encoder", "attention")
    if encoder not in ENCODERS:
        raise ValueError(f"encoder {encoder!r}; allowed: {', '.join(ENCODERS)}")
    idx = tuple(state_index(spec))
    ese = (Dense("ese.net.0", 3, D, "relu"),) + tuple(
        Dense(f"ese.net.{2 + 3 * i}", D, D, "tanh") for i in range(int(g("ese_layers")))
    )
    es_in = (Tensor("es_in_w", (len(idx),)), Tensor("es_in_b", (len(idx),))) if idx else ()
    common = dict(encoder=encoder, P=P, d_model=D, d_koop=d, state_idx=idx, es_in=es_in)
    n_g = d - len(idx)
    if encoder == "window_mlp":
        n = int(g("mlp_layers"))
        wmlp = tuple(Dense(f"wmlp.{i}", P * 5 if i == 0 else D, D, "relu") for i in range(n))
        return EncoderLayout(ese=(), fuse=Dense("fuse.lin", D, 2 * n_g, "glu"), wmlp=wmlp, **common)
    if not g("adaptive"):
        return EncoderLayout(ese=ese, fuse=Dense("fuse.lin", D, 2 * n_g, "glu"), **common)
    H, da, Fh, K = int(g("n_heads")), int(g("d_att")), int(g("d_ffn")), int(g("n_scenarios"))
    return EncoderLayout(
        ese=ese,
        fuse=Dense("fuse.lin", 2 * D, 2 * n_g, "glu"),
        ite=Dense("ite.lin", 5, D, "relu"),
        attention=(Attention("dti", D, H, da, Fh), Attention("dsr.layer", D, H, da, Fh)),
        dsr_se=Tensor("dsr.se", (D,)),
        dsr_head=Dense("dsr.head", D, K, "softmax"),
        dcse_wfc=Tensor("dcse.w_fc", (D, K)),
        **common,
    )
