"""Local systems on a user's SUMO network: who is a CAV, what each CAV sees, per step.

A *local system* (paper Remark 3) is one car-following chain on one lane, head first:

    [head, CAV, follower, follower, ..., (CAV, follower, ...)]

- the head is the CAV's leader (``vehicle.getLeader``) with a gap of at most
  ``lookahead`` [m]; a CAV without such a leader has nothing to react to and is left
  to SUMO (status ``no_leader``);
- behind the CAV, its followers are collected along the follower chain while their
  front bumper is at most ``communication_range`` [m] behind the rear bumper of the
  nearest CAV ahead of them in the chain; a second CAV inside that range joins the
  same system (several CAVs in one system, the composition AdapKoopPC builds its
  predictor for) and restarts the range from its own rear bumper.

The follower chain is the inverse of the leader relation: ``x`` follows ``y`` when
``getLeader(x) == y``. Where two vehicles have the same leader (two lanes joining),
the one on the leader's lane, else the nearer one, is the follower; the other one is
not part of the chain. The relation follows SUMO's own car-following: it crosses
edges and junctions along each vehicle's route, and a vehicle that changes lanes
leaves its old chain in the same step.

:func:`find_systems` is the pure part (unit-tested without SUMO); :class:`TrafficReader`
reads every vehicle from ``traci`` / ``libsumo``, keeps each id's ``[v, h, dv, a, l]``
history (:class:`~koopsumo.sim.history.HistoryBank`) and builds one Observation per system.
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from koopsumo import P_HISTORY
from koopsumo.observation import Observation
from koopsumo.sim.history import HistoryBank
from koopsumo.sim.leader_gap import correct_clipped_gaps
from koopsumo.sim.v2v import ahead_of

#: SUMO vClass -> model class; other classes fall back to the class of nearest length
DEFAULT_CLASS_MAP: dict[str, str] = {
    "passenger": "car",
    "truck": "truck",
    "trailer": "truck",
    "bus": "truck",
    "coach": "truck",
    "delivery": "truck",
}
#: a CAV whose lane ends for its route within max(GUARD_MIN_M, GUARD_S * v) [m] is left
#: to SUMO's lane changer, as is one that approaches a traffic light or a link without
#: priority that close (speed mode 0 would ignore both), and one whose leader is that
#: close to a traffic light (status ``leader_at_signal``)
GUARD_MIN_M, GUARD_S = 100.0, 8.0


@dataclass
class VehicleInfo:
    """What does not change while a vehicle drives (read once, at first sight)."""

    sumo_type: str
    vclass: str
    model_class: str  #: "car" / "truck"
    mapped: bool  #: False: fallback by length, no class_map entry
    length: float  #: [m]
    min_gap: float  #: [m]
    is_cav: bool
    idm: dict[str, float]


@dataclass
class TrafficState:
    """All vehicles at time ``t`` (arrays aligned with ``ids``; SI units)."""

    t: float
    ids: list[str]
    speed: np.ndarray
    accel: np.ndarray
    lane: list[str]
    lane_pos: np.ndarray  #: front bumper along its lane [m]
    leader: np.ndarray  #: index into ids, -1: none within lookahead
    gap: np.ndarray  #: bumper-to-bumper gap to that leader [m], nan: none
    length: np.ndarray
    is_cav: np.ndarray
    eligible: np.ndarray  #: CAV that may be controlled this step
    status: dict[str, str] = field(default_factory=dict)  #: CAV id -> why (not) controlled


@dataclass
class LocalSystem:
    """One local system: ``key`` is its first CAV's id (stable while that CAV leads it)."""

    key: str
    obs: Observation
    members: list[int]  #: indices into the TrafficState, head first

    @property
    def cav_ids(self) -> list[str]:
        return [v for v, c in zip(self.obs.ids, self.obs.is_cav, strict=False) if c]


def find_systems(
    leader: np.ndarray, gap: np.ndarray, length: np.ndarray, lane: list[str], eligible: np.ndarray, comm_range: float
) -> list[list[int]]:
    """Partition the leader graph into local systems.

    Args:
        leader: (n,) index of each vehicle's leader, -1 when it has none (already
            limited to the lookahead).
        gap: (n,) bumper-to-bumper gap to that leader [m].
        length: (n,) vehicle lengths [m].
        lane: (n,) lane ids (a follower on its leader's lane wins a tie).
        eligible: (n,) CAVs that may be controlled.
        comm_range: how far behind a CAV's rear bumper it sees [m].

    Returns:
        One index list per system, head first, then the chain behind it; systems are
        disjoint except that a head may also belong to the system ahead of it.
    """
    n = len(leader)
    eligible = np.asarray(eligible, dtype=bool) & (np.asarray(leader) >= 0)  # a CAV needs a head
    follower = np.full(n, -1)
    for i in range(n):
        j = int(leader[i])
        if j >= 0 and (follower[j] < 0 or _rank(i, j, lane, gap) < _rank(int(follower[j]), j, lane, gap)):
            follower[j] = i

    systems: list[list[int]] = []
    taken: set[int] = set()
    cavs = [int(c) for c in np.flatnonzero(eligible)]
    # a CAV within range behind another joins its system; on a ring all may be: the rest start one each
    first = [c for c in cavs if not _covered(c, leader, follower, gap, length, eligible, comm_range)]
    for c in (x for x in first + cavs if x not in taken):
        members, cur, d = [int(leader[c]), c], c, 0.0
        taken.add(c)
        while True:
            x = int(follower[cur])
            if x < 0 or x in taken or x == members[0]:
                break
            d = float(gap[x]) if eligible[cur] else d + float(length[cur]) + float(gap[x])
            if d > comm_range:
                break
            members.append(x)
            taken.add(x)
            cur = x
        systems.append(members)
    return systems


def _covered(
    c: int,
    leader: np.ndarray,
    follower: np.ndarray,
    gap: np.ndarray,
    length: np.ndarray,
    eligible: np.ndarray,
    comm_range: float,
) -> bool:
    """Is CAV c within range behind an eligible CAV ahead (through follower links)?"""
    d, cur, seen = float(gap[c]), c, {c}
    while True:
        j = int(leader[cur])
        if j < 0 or follower[j] != cur or j in seen or d > comm_range:
            return False
        if eligible[j]:
            return True
        seen.add(j)
        d += float(length[j])
        if leader[j] < 0:
            return False
        d += float(gap[j])
        cur = j


def _rank(i: int, j: int, lane: list[str], gap: np.ndarray) -> tuple[int, float]:
    """Tie-break key of follower candidate i of leader j (smaller wins)."""
    return (0 if lane[i] == lane[j] else 1, float(gap[i]))


class TrafficReader:
    """Reads every vehicle each step, decides CAVs, finds systems (traci or libsumo).

    Args:
        spec: the scenario's ``sumo`` section (:class:`koopsumo.config.SumoSpec`).
        seed: seed of the CAV share draw when ``spec.cav.seed`` is unset.
        ref_length: model class -> reference length [m] for the fallback by length.
        history: steps kept per vehicle (>= P = 31).
    """

    def __init__(self, spec: Any, seed: int, ref_length: dict[str, float], history: int = P_HISTORY) -> None:
        self.spec = spec
        self.seed = int(spec.cav.seed if spec.cav.seed is not None else seed)
        self.ref_length = dict(ref_length)
        self.class_map = {**DEFAULT_CLASS_MAP, **dict(spec.class_map)}
        self.bank = HistoryBank(max(int(history), 2))
        self.info: dict[str, VehicleInfo] = {}
        self.fallbacks: dict[str, dict[str, Any]] = {}  #: "vclass/vtype" -> {n, as}
        self._lane: dict[str, str] = {}
        self._hold_until: dict[str, float] = {}
        self._lane_len: dict[str, float] = {}
        self._slots = np.zeros(0, dtype=int)
        self._lanes = set(spec.lanes) if spec.lanes else None
        self._seen: set[str] = set()
        self.n_cav = 0
        self.lane_changes = 0  #: all vehicles
        self.lane_changes_cav = 0

    @property
    def n_seen(self) -> int:
        """Vehicles seen so far (distinct ids)."""
        return len(self._seen)

    # ---- per vehicle, once -----------------------------------------------------------
    def is_cav(self, vid: str, sumo_type: str) -> bool:
        """The scenario's CAV rule; a share is drawn per vehicle id (order independent)."""
        rule = self.spec.cav
        if rule.vtype is not None:
            return sumo_type in rule.vtype
        if rule.of_vtype is not None and sumo_type not in rule.of_vtype:
            return False
        u = np.random.default_rng([self.seed, zlib.crc32(vid.encode())]).random()
        return bool(u < rule.share)

    def model_class(self, sumo_type: str, vclass: str, length: float) -> tuple[str, bool]:
        """(model class, mapped?): class_map by vType id, then by vClass, else the class
        whose reference length is nearest (stated fallback, reported as a warning)."""
        if sumo_type in self.spec.class_map:
            return self.spec.class_map[sumo_type], True
        if vclass in self.class_map:
            return self.class_map[vclass], True
        cls = min(self.ref_length, key=lambda c: abs(self.ref_length[c] - length))
        entry = self.fallbacks.setdefault(f"{vclass}/{sumo_type}", {"n": 0, "as": cls, "length": length})
        entry["n"] += 1
        return cls, False

    def _first_sight(self, tv: Any, vid: str) -> VehicleInfo:
        typ, vclass, length = tv.getTypeID(vid), tv.getVehicleClass(vid), float(tv.getLength(vid))
        cls, mapped = self.model_class(typ, vclass, length)
        cav = self.is_cav(vid, typ)
        idm = {
            "a": float(tv.getAccel(vid)),
            "b": float(tv.getDecel(vid)),
            "s0": float(tv.getMinGap(vid)),
            "T": float(tv.getTau(vid)),
            "v0": float(tv.getMaxSpeed(vid)),
            "delta": 4.0,
            "length": length,
        }
        if vid not in self._seen:  # a teleported vehicle may come back
            self._seen.add(vid)
            self.n_cav += int(cav)
        return VehicleInfo(typ, vclass, cls, mapped, length, idm["s0"], cav, idm)

    # ---- per step --------------------------------------------------------------------
    def read(self, traci: Any) -> TrafficState:
        """One pass of getters over every vehicle; updates the histories."""
        tv = traci.vehicle
        t = float(traci.simulation.getTime())
        ids = list(tv.getIDList())
        for vid in ids:
            if vid not in self.info:
                self.info[vid] = self._first_sight(tv, vid)
        present = set(ids)
        for vid in [v for v in self.info if v not in present]:
            del self.info[vid]
            self._lane.pop(vid, None)
            self._hold_until.pop(vid, None)
        n = len(ids)
        index = {v: i for i, v in enumerate(ids)}
        look = float(self.spec.lookahead)
        dist = max(look, float(self.spec.communication_range))
        speed, accel, pos = np.zeros(n), np.zeros(n), np.zeros(n)
        leader, gap, clipped = np.full(n, -1), np.full(n, np.nan), np.zeros(n, dtype=bool)
        lanes: list[str] = []
        for i, vid in enumerate(ids):
            speed[i], accel[i] = tv.getSpeed(vid), tv.getAcceleration(vid)
            lanes.append(tv.getLaneID(vid))
            pos[i] = tv.getLanePosition(vid)
            lead = tv.getLeader(vid, dist)
            if lead and lead[0] and lead[0] in index:
                g = float(lead[1]) + self.info[vid].min_gap  # getLeader excludes the minGap
                if g <= dist:
                    leader[i], gap[i], clipped[i] = index[lead[0]], g, float(lead[1]) == 0.0
        length = np.array([self.info[v].length for v in ids])
        gap = correct_clipped_gaps(traci, lanes, pos, length, leader, gap, clipped, self._lane_len)
        is_cav = np.array([self.info[v].is_cav for v in ids], dtype=bool)
        # history features; no leader: h = lookahead (the model's view of a free road), dv = 0
        has = leader >= 0
        h = np.where(has, np.minimum(np.nan_to_num(gap, nan=look), look), look)
        dv = np.where(has, speed[np.maximum(leader, 0)] - speed, 0.0)
        self._slots = self.bank.update(ids, np.stack([speed, h, dv, accel, length], axis=1))
        st = TrafficState(t, ids, speed, accel, lanes, pos, leader, gap, length, is_cav, np.zeros(n, dtype=bool))
        self._eligibility(traci, st, look)
        return st

    def _lane_changes(self, st: TrafficState) -> None:
        """Count lane changes (same edge, other lane); a CAV that changed is held back."""
        for i, (vid, lane) in enumerate(zip(st.ids, st.lane, strict=False)):
            prev = self._lane.get(vid)
            self._lane[vid] = lane
            same_edge = prev is not None and prev.rsplit("_", 1)[0] == lane.rsplit("_", 1)[0]
            if same_edge and prev != lane and not lane.startswith(":"):
                self.lane_changes += 1
                if st.is_cav[i]:
                    self.lane_changes_cav += 1
                    self._hold_until[vid] = st.t + float(self.spec.rejoin_hold)

    def _eligibility(self, traci: Any, st: TrafficState, look: float) -> None:
        self._lane_changes(st)
        for i in np.flatnonzero(st.is_cav):
            vid, lane = st.ids[i], st.lane[i]
            edge = lane.rsplit("_", 1)[0]
            if st.t < self._hold_until.get(vid, -math.inf):
                st.status[vid] = "lane_change"
            elif self._lanes is not None and lane not in self._lanes and edge not in self._lanes:
                st.status[vid] = "lane_filter"
            elif st.leader[i] < 0 or st.gap[i] > look:
                st.status[vid] = "no_leader"
            elif not lane.startswith(":") and self._guarded(
                traci, vid, lane, float(st.lane_pos[i]), float(st.speed[i])
            ):
                st.status[vid] = "junction_or_lane_end"
            elif self._signal_ahead(traci, st.ids[st.leader[i]], float(st.speed[st.leader[i]])):
                st.status[vid] = "leader_at_signal"
            else:
                st.status[vid] = "eligible"
                st.eligible[i] = True

    def _guarded(self, traci: Any, vid: str, lane: str, lane_pos: float, v: float) -> bool:
        """A strategic lane change, a traffic light or a yielding link close ahead."""
        tv = traci.vehicle
        guard = max(GUARD_MIN_M, GUARD_S * v)
        for item in tv.getBestLanes(vid):
            if item[0] == lane:
                if item[3] != 0 and item[1] - lane_pos < guard:
                    return True
                break
        if self._signal_ahead(traci, vid, v):
            return True
        links = tv.getNextLinks(vid)
        # (approachedLane, hasPrio, isOpen, hasFoe, via, state, direction, length); the
        # first link sits at the end of the current lane
        if not links or links[0][1]:
            return False
        if lane not in self._lane_len:
            self._lane_len[lane] = float(traci.lane.getLength(lane))
        return self._lane_len[lane] - lane_pos < guard

    @staticmethod
    def _signal_ahead(traci: Any, vid: str, v: float) -> bool:
        """A traffic light within the guard distance of ``vid`` at speed ``v`` (a leader that
        stops and starts for a signal: a head the MPC's prediction does not describe)."""
        tls = traci.vehicle.getNextTLS(vid)
        return bool(tls) and tls[0][2] < max(GUARD_MIN_M, GUARD_S * v)

    def systems(self, st: TrafficState, dt: float) -> list[LocalSystem]:
        """The local systems of this step, one Observation each (head first)."""
        out = []
        for members in find_systems(
            st.leader, st.gap, st.length, st.lane, st.eligible, float(self.spec.communication_range)
        ):
            out.append(LocalSystem(st.ids[members[1]], self._observation(st, members, dt), members))
        return out

    def _observation(self, st: TrafficState, m: list[int], dt: float) -> Observation:
        idx = np.array(m, dtype=int)
        ids = [st.ids[i] for i in m]
        speed, length = st.speed[idx], st.length[idx]
        gap = st.gap[idx].copy()
        gap[0] = np.nan
        dv = np.zeros(len(m))
        dv[1:] = speed[:-1] - speed[1:]
        pos = np.zeros(len(m))  # chain coordinate: head at its lane position, others by the gaps
        pos[0] = st.lane_pos[idx[0]]
        for k in range(1, len(m)):
            pos[k] = pos[k - 1] - length[k - 1] - gap[k]
        is_cav = st.eligible[idx].copy()
        is_cav[0] = False
        hist = self.bank.get(self._slots[idx])
        obs = Observation(
            t=st.t,
            dt=dt,
            ids=ids,
            is_cav=is_cav,
            vtype=[self.info[v].model_class for v in ids],
            length=length,
            pos=pos,
            speed=speed,
            accel=st.accel[idx],
            gap=gap,
            dv=dv,
            history=hist,
            speed_history=hist[:, :, 0],
            idm=[dict(self.info[v].idm) for v in ids],
            lane_id=st.lane[m[1]],
        )
        obs.ahead_speed, obs.ahead_dist, obs.ahead_length = ahead_of(st, m, float(self.spec.communication_range))
        return obs
