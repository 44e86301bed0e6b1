#!/usr/bin/env bash
# tests/times.sh -- `make times`: the quick start's and every problem's build and run time,
# measured, for the README's table under "Quick start" (written between its markers, not by hand).
#
# Usage: bash tests/times.sh [NAME ...]   (default: every problem; about 15 minutes)
# First the README's quick start in a fresh clone of the last commit, one command after the
# other as a newcomer types them: `make sod` (the package check, the precompiled headers,
# the library with the engine, sod, its run and its plot), `make disruption` (its object,
# the run, the plot), `make test` (the tests and every other problem built, the fast tier).
# Then for each problem:
#   first build   its object and the link, with the library (the engine of every
#                 physics) and the precompiled headers built (make build/NAME);
#   after an edit `touch problems/NAME.cpp; make build/NAME`: the object and the link;
#   make NAME     the default run and its plot (wall and CPU seconds).
# The times are this machine's, one run each, beside whatever else runs (they drift by
# 15-30% between runs). Writes output/bench/times.md and docs/data/times.md (the validation
# report's copy, which tests/report.py then rewrites); with every problem, also README.md.
set -uo pipefail
cd "$(dirname "$0")/.."
out=output/bench
mkdir -p $out
make --no-print-directory -s build/libshatter.a build/pch/external.hpp.gch > /dev/null || exit 1
problems=${*:-$(ls problems/*.cpp | xargs -n1 basename | sed 's/\.cpp$//')}
timed() {  # timed COMMAND...: "wall cpu" seconds of COMMAND (its output discarded)
    /usr/bin/time -f "%e %U %S" -o /tmp/times.$$ "$@" > /dev/null 2>&1 || echo "times: '$*' failed" >&2
    awk '{printf "%.0f %.0f", $1, $2 + $3}' /tmp/times.$$
}
table=$out/times.md
fresh=$(mktemp -d)
git clone -q . $fresh/shatter
read -r f_wall f_cpu < <(timed make -C $fresh/shatter sod)
read -r d_wall d_cpu < <(timed make -C $fresh/shatter disruption)
read -r t_wall t_cpu < <(timed make -C $fresh/shatter test)
rm -rf $fresh
{
    echo "The quick start in a fresh clone, one command after the other: \`make sod\` $f_wall s of wall ($f_cpu s of CPU:"
    echo "the first build), then \`make disruption\` $d_wall s ($d_cpu s), then \`make test\` $t_wall s ($t_cpu s)."
    echo
    echo "| problem | first build: wall / CPU s | after an edit: wall / CPU s | \`make NAME\`: wall / CPU s |"
    echo "|---|---|---|---|"
} | tee $table
for name in $problems; do
    rm -f build/$name build/obj/problems/$name.o
    read -r b_wall b_cpu < <(timed make build/$name)
    touch problems/$name.cpp
    read -r e_wall e_cpu < <(timed make build/$name)
    read -r r_wall r_cpu < <(timed make $name)
    line="| \`$name\` | $b_wall / $b_cpu | $e_wall / $e_cpu | $r_wall / $r_cpu |"
    echo "$line" | tee -a $table
done
rm -f /tmp/times.$$
if [ $# -eq 0 ]; then  # the README's table and the report's copy (a subset of the problems changes neither)
    bash tests/readme_table.sh times $table
    echo "times: written to $table and README.md"
    bash tests/publish.sh times $table
fi
