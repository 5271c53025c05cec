"""HighD reader and car-following event extraction.

Files per recording NN (docs/DESIGN.md): ``NN_tracks.csv`` (25 Hz, x/y the upper-left
corner of the bounding box, ``width`` the length along the road), ``NN_tracksMeta.csv``
(class, drivingDirection 1: x decreasing, 2: x increasing) and ``NN_recordingMeta.csv``
(frameRate).

Gap. Bumper to bumper from the two bounding boxes and the driving direction:
direction 2 (moving +x): front = x + width, rear = x, so gap = x_L - (x_F + w_F);
direction 1 (moving -x): front = x, rear = x + width, so gap = x_F - (x_L + w_L).
This is checked against ``dhw`` per recording: dhw is accepted either as the gap
itself or as front-to-front distance (gap + leader length); whichever convention
matches within 0.5 m for >= 90 % of the followed frames is reported, and a recording
where neither matches raises :class:`DataError` (the boxes or the file are wrong).

Event criteria, after the car-following extraction of Mo et al. (2021, physics-
informed deep learning car-following on HighD; thresholds here configurable since
their exact values could not be checked in this workspace):

1. the follower keeps the SAME leader (``precedingId`` constant, non-zero),
2. both stay in the SAME lane (follower and leader ``laneId`` equal and constant),
   i.e. no lane change by either during the event,
3. the event lasts at least ``min_duration_s`` (15 s),
4. the gap stays positive and below ``max_gap_m`` (100 m), so that the follower
   really interacts with the leader.

Resampling: every 3rd frame of 25 Hz, i.e. dt = 0.12 s. Speeds are |xVelocity|;
acceleration is xAcceleration signed along the driving direction.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from koopsumo.data.events import contiguous_runs, validate_events
from koopsumo.errors import DataError

TRACK_COLUMNS = (
    "frame",
    "id",
    "x",
    "width",
    "xVelocity",
    "xAcceleration",
    "dhw",
    "precedingXVelocity",
    "precedingId",
    "laneId",
)
META_COLUMNS = ("id", "width", "class", "drivingDirection")


def recording_ids(folder: str | Path) -> list[str]:
    """The NN prefixes of all recordings in ``folder`` that have all three files."""
    folder = Path(folder)
    if not folder.is_dir():
        raise DataError(f"HighD: folder {folder} not found")
    ids = sorted(p.name.split("_")[0] for p in folder.glob("*_tracks.csv"))
    ids = [
        i for i in ids if (folder / f"{i}_tracksMeta.csv").is_file() and (folder / f"{i}_recordingMeta.csv").is_file()
    ]
    if not ids:
        raise DataError(f"HighD: no NN_tracks.csv + NN_tracksMeta.csv + NN_recordingMeta.csv in {folder}")
    return ids


def _read(path: Path, cols: tuple[str, ...]) -> pd.DataFrame:
    try:
        df = pd.read_csv(path)
    except (OSError, ValueError, pd.errors.ParserError) as exc:
        raise DataError(f"HighD: {path} cannot be read ({exc})") from exc
    missing = [c for c in cols if c not in df.columns]
    if missing:
        raise DataError(f"HighD: {path.name} lacks columns {missing}")
    return df


def read_highd_recording(
    folder: str | Path, rec: str, min_duration_s: float = 15.0, max_gap_m: float = 100.0, every: int = 3
) -> tuple[pd.DataFrame, dict]:
    """Car-following events of one recording, resampled to every ``every``-th frame.

    Returns:
        (events DataFrame, report dict with the dhw check: convention, match share).
    """
    folder = Path(folder)
    tracks = _read(folder / f"{rec}_tracks.csv", TRACK_COLUMNS)
    meta = _read(folder / f"{rec}_tracksMeta.csv", META_COLUMNS)
    rmeta = _read(folder / f"{rec}_recordingMeta.csv", ("id", "frameRate"))
    fps = float(rmeta["frameRate"].iloc[0])
    if abs(fps - 25.0) > 1e-6:
        raise DataError(f"HighD: recording {rec} frameRate {fps}; expected 25 Hz (dt 0.12 s = 3 frames)")
    m = meta.set_index("id")
    t = tracks.loc[:, list(TRACK_COLUMNS)].copy()
    t["dir"] = t["id"].map(m["drivingDirection"])
    lead = t.loc[:, ["frame", "id", "x", "width", "xVelocity", "laneId"]].rename(
        columns={"id": "precedingId", "x": "x_l", "width": "w_l", "xVelocity": "vx_l", "laneId": "lane_l"}
    )
    t = t[t["precedingId"] != 0].merge(lead, on=["frame", "precedingId"], how="inner")
    t = t.sort_values(["id", "frame"]).reset_index(drop=True)
    sgn = np.where(t["dir"].to_numpy() == 2, 1.0, -1.0)
    x_f, w_f, x_l, w_l = (t[c].to_numpy(np.float64) for c in ("x", "width", "x_l", "w_l"))
    gap = np.where(sgn > 0, x_l - (x_f + w_f), x_f - (x_l + w_l))
    t["gap"] = gap
    report = _check_dhw(rec, gap, t["dhw"].to_numpy(np.float64), w_l)
    # runs: same follower, same leader, same lane for both, consecutive frames
    new = (
        (t["id"] != t["id"].shift())
        | (t["precedingId"] != t["precedingId"].shift())
        | (t["laneId"] != t["laneId"].shift())
        | (t["frame"].diff() != 1)
    )
    run = new.cumsum().to_numpy()
    ok = (t["laneId"] == t["lane_l"]).to_numpy() & (gap > 0) & (gap < max_gap_m)
    min_frames = int(np.ceil(min_duration_s * fps))
    cls = m["class"].astype(str).str.lower().map(lambda c: "truck" if c in ("truck", "bus") else "car")
    events = []
    for r in np.unique(run):
        idx = np.flatnonzero(run == r)
        for i, j in contiguous_runs(ok[idx], min_frames):
            sel = idx[i:j][::every]
            events.append(_piece(rec, t.iloc[sel], sgn[sel], fps, cls))
    if not events:
        return pd.DataFrame(
            columns=["event_id", "t", "v", "a", "h", "v_leader", "length", "leader_length", "vtype", "leader_vtype"]
        ), report
    return validate_events(pd.concat(events, ignore_index=True), where=f"HighD {rec}"), report


def _piece(rec: str, g: pd.DataFrame, s: np.ndarray, fps: float, cls: pd.Series) -> pd.DataFrame:
    """One run's rows ``g`` (follower-leader frames, ``s`` the driving direction's sign) as an event."""
    fid, lid = int(g["id"].iloc[0]), int(g["precedingId"].iloc[0])
    return pd.DataFrame(
        {
            "event_id": f"highd:{rec}:{fid}-{lid}:{int(g['frame'].iloc[0])}",
            "t": (g["frame"].to_numpy() - g["frame"].iloc[0]) / fps,
            "v": np.abs(g["xVelocity"].to_numpy(np.float64)),
            "a": s * g["xAcceleration"].to_numpy(np.float64),
            "h": g["gap"].to_numpy(np.float64),
            "v_leader": np.abs(g["vx_l"].to_numpy(np.float64)),
            "length": g["width"].to_numpy(np.float64),
            "leader_length": g["w_l"].to_numpy(np.float64),
            "vtype": cls.get(fid, "car"),
            "leader_vtype": cls.get(lid, "car"),
        }
    )


def _check_dhw(
    rec: str, gap: np.ndarray, dhw: np.ndarray, w_l: np.ndarray, tol_m: float = 0.5, min_share: float = 0.9
) -> dict:
    valid = dhw > 0
    if not np.any(valid):
        return {"recording": rec, "dhw_convention": "unchecked (no dhw)", "dhw_match_share": float("nan")}
    share_gap = float(np.mean(np.abs(gap[valid] - dhw[valid]) < tol_m))
    share_f2f = float(np.mean(np.abs(gap[valid] + w_l[valid] - dhw[valid]) < tol_m))
    conv, share = ("gap", share_gap) if share_gap >= share_f2f else ("front_to_front", share_f2f)
    if share < min_share:
        raise DataError(
            f"HighD {rec}: bounding-box gap matches dhw for only {share:.0%} of frames "
            f"(either convention); check x/width/drivingDirection"
        )
    return {"recording": rec, "dhw_convention": conv, "dhw_match_share": share}


def read_highd(
    folder: str | Path, recordings: list[str] | None = None, min_duration_s: float = 15.0, max_gap_m: float = 100.0
) -> pd.DataFrame:
    """Events of all (or the listed) recordings in a HighD ``data`` folder."""
    recs = recordings or recording_ids(folder)
    frames = [read_highd_recording(folder, r, min_duration_s, max_gap_m)[0] for r in recs]
    frames = [f for f in frames if len(f)]
    if not frames:
        raise DataError(f"HighD: no car-following event of >= {min_duration_s} s in {folder}")
    return validate_events(pd.concat(frames, ignore_index=True), where="HighD")
