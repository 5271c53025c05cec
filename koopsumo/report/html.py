"""One self-contained HTML page: figures inline as base64 PNG, tables as HTML, no
external assets. A small script marks ``<body data-figures="ok">`` once every image has
decoded (naturalWidth > 0), ``"broken"`` when one failed, so a headless browser can check
that the page draws every figure."""

from __future__ import annotations

import base64
import html
import math
from typing import Any

import pandas as pd

from koopsumo.metric_registry import METRICS
from koopsumo.report.tables import ABSOLUTE

STYLE = """
body{font-family:system-ui,-apple-system,Segoe UI,Helvetica,Arial,sans-serif;margin:24px;color:#222;max-width:1700px}
h1{font-size:22px} h2{font-size:18px;margin-top:32px;border-bottom:1px solid #ccc} h3{font-size:15px}
table{border-collapse:collapse;font-size:13px;margin:8px 0}
th,td{border:1px solid #ccc;padding:3px 8px;text-align:right} th{background:#f3f3f3}
td.l,th.l{text-align:left} .better{color:#0a7d2c} .worse{color:#b00020} .note{color:#555;font-size:13px}
img{max-width:100%;height:auto;display:block;margin:6px 0}
"""

SCRIPT = """
function koopsumoCheckFigures(){
  var imgs=Array.prototype.slice.call(document.images);
  var done=imgs.filter(function(i){return i.complete;});
  var ok=imgs.filter(function(i){return i.complete&&i.naturalWidth>0;});
  var b=document.body;
  b.setAttribute('data-images',String(imgs.length));
  b.setAttribute('data-decoded',String(ok.length));
  b.setAttribute('data-figures',ok.length===imgs.length?'ok':(done.length===imgs.length?'broken':'pending'));
}
window.addEventListener('load',koopsumoCheckFigures);
"""


def esc(x: Any) -> str:
    return html.escape(str(x))


def img(png: bytes, alt: str) -> str:
    return f'<img alt="{esc(alt)}" src="data:image/png;base64,{base64.b64encode(png).decode("ascii")}">'


def fmt(v: Any) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "–"
    if isinstance(v, (int,)) and not isinstance(v, bool):
        return str(v)
    try:
        f = float(v)
    except (TypeError, ValueError):
        return esc(v)
    if f == 0:
        return "0"
    return f"{f:.4g}" if abs(f) < 1e5 else f"{f:.0f}"


def _delta_class(metric: str, d: float | None) -> str:
    if d is None or abs(d) < 1e-9:
        return ""
    better = METRICS[metric].better if metric in METRICS else "none"  # koopsumo.metric_registry
    if better == "higher":
        return "better" if d > 0 else "worse"
    if better == "lower":
        return "better" if d < 0 else "worse"
    return ""


def _title(metric: str) -> str:
    """`` title="key: description"`` of a registry metric (shown on hovering its name)."""
    m = METRICS.get(metric)
    return f' title="{esc(m.key)}: {esc(m.description)}"' if m else ""


def _finite(v: Any) -> float | None:
    try:
        f = float(v)
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) else None


def headline_html(tab: pd.DataFrame, baseline: str) -> str:
    """Rows = metrics, columns = runs; 'value (+x.x %)' against the baseline run."""
    runs = list(dict.fromkeys(tab["run"]))
    partial = set(tab.loc[tab["partial"].astype(bool), "run"]) if "partial" in tab else set()
    head = "".join(
        f"<th>{esc(r)}{' (baseline)' if r == baseline else ''}"
        f"{' <span class=worse>(partial: ended early)</span>' if r in partial else ''}</th>"
        for r in runs
    )
    rows = []
    for metric, g in tab.groupby("metric", sort=False):
        cells = []
        for r in runs:
            row = g[g["run"] == r].iloc[0]
            d = _finite(row["delta_pct"])
            extra = f' <span class="{_delta_class(metric, d)}">({d:+.1f} %)</span>' if d is not None else ""
            a = _finite(row.get("delta"))
            if d is None and a is not None and metric in ABSOLUTE:
                extra = f" ({a:+.3g} {esc(row['unit'])})"
            cells.append(f"<td>{fmt(row['value'])}{extra}</td>")
        first = g.iloc[0]
        rows.append(
            f'<tr><td class="l"{_title(metric)}>{esc(first["label"])}</td><td class="l">{esc(first["unit"])}</td>'
            f"{''.join(cells)}</tr>"
        )
    return f'<table><tr><th class="l">metric</th><th class="l">unit</th>{head}</tr>' + "".join(rows) + "</table>"


def sweep_html(tab: pd.DataFrame, keys: list[str], metrics: list[tuple[str, str]]) -> str:
    """Per group and share: mean ± std (n), change of the mean against the baseline group."""
    mets = [(m, lab) for m, lab in metrics if f"{m}_mean" in tab]
    head = "".join(f"<th{_title(m)}>{esc(lab)}</th>" for m, lab in mets)
    rows = []
    for _, r in tab.iterrows():
        cells = []
        for m, _ in mets:
            d = r.get(f"{m}_delta_pct")
            d = float(d) if d is not None and pd.notna(d) else None
            dsd = r.get(f"{m}_delta_pct_std")
            spread = f" ± {float(dsd):.1f}" if dsd is not None and pd.notna(dsd) else ""
            extra = f'<br><span class="{_delta_class(m, d)}">{d:+.1f}{spread} %</span>' if d is not None else ""
            sd = r[f"{m}_std"]
            cells.append(f"<td>{fmt(r[f'{m}_mean'])}{' ± ' + fmt(sd) if pd.notna(sd) else ''}{extra}</td>")
        key_cells = "".join(f'<td class="l">{fmt(r[k])}</td>' for k in keys)
        rows.append(f"<tr>{key_cells}<td>{int(r['n'])}</td>{''.join(cells)}</tr>")
    key_head = "".join(f'<th class="l">{esc(k)}</th>' for k in keys)
    return f"<table><tr>{key_head}<th>runs</th>{head}</tr>" + "".join(rows) + "</table>"


def page(title: str, sections: list[str]) -> str:
    return (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
        f'<title>{esc(title)}</title><style>{STYLE}</style></head>\n<body data-figures="pending">\n'
        f"<h1>{esc(title)}</h1>\n" + "\n".join(sections) + f"\n<script>{SCRIPT}</script>\n</body></html>\n"
    )
