#!/usr/bin/env bash
# tests/copy_problem.sh -- a student's own problem, made as the README says: copy a problem
# and its plot script under a new name, `make NAME`, and check that every name is the new one.
#
# Usage: bash tests/copy_problem.sh [NAME]      (make copy-problem; part of make check)
# Copies problems/sod.cpp and plots/sod.gp to NAME (default student_copy: not lax, the
# README's own example, which a student may have made), runs `make NAME` at a low resolution
# and checks: the run says NAME (progress, result line problem=NAME, an error's
# prefix), writes output/NAME, plots plots/NAME.png and leaves plots/sod.png as it was. The
# copies and everything built from them are removed afterwards, whatever the outcome.
set -uo pipefail
cd "$(dirname "$0")/.."
name=${1:-student_copy}
[ -e problems/$name.cpp ] && { echo "copy_problem: problems/$name.cpp exists; give another name"; exit 2; }
cleanup() {
    rm -rf problems/$name.cpp plots/$name.gp plots/$name.png output/$name build/$name \
        build/obj/problems/$name.o build/obj/problems/$name.o.d
}
trap cleanup EXIT
failed=0
check() {  # check DESCRIPTION COMMAND...
    local what=$1; shift
    if "$@" > /dev/null 2>&1; then echo "  ok      $what"; else echo "  FAILED  $what"; failed=1; fi
}
sod_png_before=$( [ -f plots/sod.png ] && md5sum < plots/sod.png || echo none)

echo "copy_problem: cp problems/sod.cpp problems/$name.cpp; cp plots/sod.gp plots/$name.gp; make $name"
cp problems/sod.cpp problems/$name.cpp
cp plots/sod.gp plots/$name.gp
log=$(mktemp)
make --no-print-directory $name ARGS='N=200' > "$log" 2>&1
status=$?
check "make $name succeeds" test $status -eq 0
check "the result line says problem=$name" grep -q "^result: problem=$name " "$log"
check "the progress lines say $name:" grep -q "^$name: " "$log"
check "nothing says sod:" bash -c "! grep -q '^sod: \|problem=sod' '$log'"
check "the output is in output/$name" test -s output/$name/profile.dat
check "make prints plot: plots/$name.png" grep -q "^plot: plots/$name.png$" "$log"
check "plots/$name.png is written" test -s plots/$name.png
check "plots/sod.png is untouched" test "$sod_png_before" = "$( [ -f plots/sod.png ] && md5sum < plots/sod.png || echo none)"
./build/$name N=2OO > "$log" 2>&1
check "a bad value is refused, exit 2" test $? -eq 2
check "the error names $name" grep -q "^$name: error: " "$log"
./build/$name help > "$log" 2>&1
check "help names $name" grep -q "$name" "$log"
check "help's default output is output/$name" grep -q "output/$name" "$log"
rm -f "$log"
if [ $failed -eq 0 ]; then echo "copy_problem: passed"; else echo "copy_problem: FAILED"; fi
exit $failed
