"""Refresh the measured tables inside ``docs/RESULTS.md`` from the experiments' outputs.

Every block between ``<!-- table: <root>/<experiment> -->`` and ``<!-- /table -->`` is
replaced by that experiment's ``table.md`` (under ``results/``), so the numbers in the
document are always the ones the last run wrote; the prose around them is kept.

    python experiments/collect_results.py [--doc docs/RESULTS.md]
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BLOCK = re.compile(r"(<!-- table: (?P<name>[\w./-]+) -->\n)(?P<body>.*?)(<!-- /table -->)", re.S)


def refresh(doc: Path, results: Path) -> int:
    """Replace every table block of ``doc``; return how many were found on disk."""
    text = doc.read_text()
    found = 0

    def sub(m: re.Match) -> str:
        nonlocal found
        table = results / m.group("name") / "table.md"
        if not table.is_file():
            return m.group(0)
        found += 1
        body = table.read_text().split("\n", 1)[1].lstrip("\n")  # drop the '# title' line
        return f"{m.group(1)}{body}{m.group(4)}"

    doc.write_text(BLOCK.sub(sub, text))
    return found


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--doc", type=Path, default=ROOT / "docs" / "RESULTS.md")
    ap.add_argument("--results", type=Path, default=ROOT / "results")
    args = ap.parse_args()
    n = refresh(args.doc, args.results)
    print(f"{args.doc}: {n} table(s) refreshed")


if __name__ == "__main__":
    main()
