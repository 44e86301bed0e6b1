#!/usr/bin/env bash
# tests/publish.sh SECTION TABLE -- a measured table into the validation report: TABLE copied into
# docs/data/, SECTION's line in docs/data/stamp.txt (the date, the revision, the machine, and
# BENCH_NOTE='...' if set: what else ran), then docs/validation.md rewritten (tests/report.py).
# Called by tests/bench.sh for each section and by tests/times.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
section=$1 table=$2
mkdir -p docs/data docs/plots
[ "$table" -ef "docs/data/$(basename "$table")" ] || cp "$table" "docs/data/$(basename "$table")"
stamp="$section: $(date -u +%F), revision $(git rev-parse --short HEAD 2>/dev/null || echo unknown), $(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs))${BENCH_NOTE:+; $BENCH_NOTE}"
{ grep -v "^$section: " docs/data/stamp.txt 2>/dev/null || true; echo "$stamp"; } | sort > docs/data/stamp.new
mv docs/data/stamp.new docs/data/stamp.txt
python3 tests/report.py
