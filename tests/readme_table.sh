#!/usr/bin/env bash
# tests/readme_table.sh NAME TABLE -- TABLE's lines into README.md between its markers
# <!-- NAME:begin ... --> and <!-- NAME:end -->, replacing what was there (tests/times.sh writes
# the times, tests/gallery.sh the problems).
set -euo pipefail
cd "$(dirname "$0")/.."
awk -v table="$2" -v name="$1" '$0 ~ "<!-- " name ":begin" {print; while ((getline l < table) > 0) print l; skip = 1; next}
    $0 ~ "<!-- " name ":end" {skip = 0} !skip' README.md > README.md.partial && mv README.md.partial README.md
