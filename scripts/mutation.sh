#!/usr/bin/env bash
# Mutation testing (mutmut 3) of koopsumo's checked core, one target at a time.
#
#   bash scripts/mutation.sh                 # every target
#   bash scripts/mutation.sh metrics safety  # some targets
#   MUTATION_MIN_SCORE=90 bash scripts/mutation.sh metrics   # fail below 90 %
#
# Each target mutates one source file and runs only the tests named for it, in a scratch
# copy of the repository (mutmut writes a mutants/ folder; the checkout stays clean).
# Prints "target: killed/total = score %" per target and the surviving mutants' diffs;
# exits 1 when a target scores below MUTATION_MIN_SCORE (default: no threshold).
# Surviving mutants and why each is equivalent or not yet killed: docs/MUTATION.md.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
PY=${PYTHON:-$ROOT/.venv/bin/python}
"$PY" -c "import mutmut" 2>/dev/null || "$PY" -m pip install -q --disable-pip-version-check "mutmut==3.8.1"

declare -A SRC TESTS
SRC[metrics]=koopsumo/metrics.py;                 TESTS[metrics]="tests/test_metrics_known.py"
SRC[safety]=koopsumo/control/safety.py;           TESTS[safety]="tests/test_safety_filter.py tests/test_safety_boundaries.py tests/test_merges_and_indices.py"
SRC[mpc]=koopsumo/predictor/mpc_problem.py;       TESTS[mpc]="tests/test_predictor_qp.py tests/test_mpc_problem_layout.py"
SRC[condensed]=koopsumo/predictor/condensed.py;   TESTS[condensed]="tests/test_predictor.py tests/test_condensed_checks.py"
SRC[config]="koopsumo/config/loading.py koopsumo/config/sections.py koopsumo/config/vtypes.py"
TESTS[config]="tests/test_config_bounds.py tests/test_config.py tests/test_config_heads.py tests/test_config_loading_known.py"
SRC[netmetrics]="koopsumo/netmetrics/sumo_files.py koopsumo/netmetrics/summary.py"
TESTS[netmetrics]="tests/test_netmetrics_hand.py tests/test_netmetrics_known.py"
SRC[report]=koopsumo/report/tables.py;            TESTS[report]="tests/test_report_tables.py"
SRC[overrides]="koopsumo/config/dotted.py koopsumo/config/messages.py"
TESTS[overrides]="tests/test_config_bounds.py tests/test_config_messages.py"
SRC[baselines]="koopsumo/control/deep_lcc/core.py koopsumo/predictor/lcc.py"
TESTS[baselines]="tests/test_baselines_deep_lcc.py tests/test_baselines_models.py tests/test_deep_lcc_core_edges.py"
# the SUMO runs of tests/test_envelope.py (stop-and-go) are too slow per mutant: its fast tests by node id
SRC[envelope]=koopsumo/control/envelope.py
TESTS[envelope]="tests/test_envelope_known.py tests/test_envelope.py::test_speed_bounds_contain_the_idm_equilibrium_at_every_speed tests/test_envelope.py::test_paper_preset_is_the_fixed_20_150 tests/test_envelope.py::test_leader_prediction tests/test_envelope.py::test_safe_gap_is_the_filters_condition tests/test_envelope.py::test_stall_counting"
SRC[reference]=koopsumo/control/adapkooppc/reference.py
TESTS[reference]="tests/test_reference_speed.py tests/test_reference_known.py tests/test_reference_vectorised.py"
ORDER=(metrics safety mpc condensed config overrides netmetrics report baselines envelope reference)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${ORDER[@]}")
min=${MUTATION_MIN_SCORE:-0}
status=0
for t in "${targets[@]}"; do
  src=${SRC[$t]:-}; tests=${TESTS[$t]:-}
  if [ -z "$src" ]; then echo "error: unknown target '$t'; allowed: ${ORDER[*]}" >&2; exit 2; fi
  missing=""; for f in $src; do [ -f "$f" ] || missing="$missing $f"; done
  if [ -n "$missing" ]; then echo "$t: skipped (missing:$missing)"; continue; fi
  work=$(mktemp -d /tmp/koopsumo-mutation-XXXXXX)
  cp -r koopsumo tests pyproject.toml "$work"/
  [ -d sumo_scenarios ] && cp -r sumo_scenarios "$work"/
  [ -d trained_models ] && cp -r trained_models "$work"/
  tests_toml=$(printf '"%s", ' $tests)
  src_toml=$(printf '"%s", ' $src)
  cat >> "$work/pyproject.toml" <<TOML

[tool.mutmut]
source_paths = [${src_toml%, }]
# the rest of the package (and the data the tests read) beside the mutated files
also_copy = ["koopsumo", "sumo_scenarios", "trained_models"]
pytest_add_cli_args_test_selection = [${tests_toml%, }]
pytest_add_cli_args = ["-p", "no:cacheprovider", "-q"]
TOML
  ( cd "$work" && "$PY" -m mutmut run >/dev/null 2>&1 || true
    "$PY" -m mutmut export-cicd-stats >/dev/null 2>&1 || true )
  read -r killed total < <("$PY" - "$work/mutants/mutmut-cicd-stats.json" <<'PYEOF'
import json, sys
s = json.load(open(sys.argv[1]))
print(s["killed"] + s.get("timeout", 0) + s.get("segfault", 0), s["total"] - s.get("skipped", 0))
PYEOF
  )
  score=$("$PY" -c "print(f'{100.0 * $killed / max($total, 1):.1f}')")
  echo "$t: $src: killed $killed/$total = $score %"
  # not killed: "survived" (a selected test ran and passed) or "not-reached" (mutmut: no selected test runs it)
  ( cd "$work" && for r in $("$PY" -m mutmut results 2>/dev/null | awk -F': ' '
        /: survived$/ {gsub(/ /, "", $1); print "survived=" $1}
        /: no tests$/ {gsub(/ /, "", $1); print "not-reached=" $1}'); do
      m=${r#*=}; echo "  ${r%%=*} $m"
      "$PY" -m mutmut show "$m" 2>/dev/null | grep -E '^[-+][^-+]' | sed 's/^/    /' || true; done )
  if "$PY" -c "import sys; sys.exit(0 if $score >= $min else 1)"; then :; else
    echo "$t: score $score % below the threshold $min %" >&2; status=1; fi
  rm -rf "$work"
done
exit $status
