#!/usr/bin/env bash
# tests/stress.sh -- `make stress`: Courant-number sweep on Sod and Sedov (largest stable
# factor), randomly perturbed initial lattices, and a run that deliberately produces a NaN
# to show the guard. Prints a table; exits 0 (it reports, it does not judge).
set -uo pipefail
cd "$(dirname "$0")/.."
out=output/stress
mkdir -p $out
get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }
echo "# Courant sweep (C_cour = C_acc = C): a factor is stable if the run ends (exit 0) with"
echo "# L1_rho within 1.5x of its value at C = 0.1 (sod 1-D N=400; sedov 2-D N=48 t_end=0.05)"
for problem in sod sedov; do
    args="N=400"; [ $problem = sedov ] && args="dim=2 N=48 t_end=0.05"
    stable=none reference="" failed=no
    for c in 0.1 0.2 0.3 0.5 0.7 1.0 1.5 2.0; do
        line=$(./build/$problem $args courant=$c accel_factor=$c out=$out/run 2>&1 | tail -1)
        code=${PIPESTATUS[0]}
        l1=$(echo "$line" | get L1_rho)
        steps=$(echo "$line" | get steps)
        [ -z "$reference" ] && reference=$l1
        ok=$(awk -v x="${l1:-nan}" -v r="${reference:-nan}" -v c="$code" \
             'BEGIN{print (c == 0 && x+0 == x && x <= 1.5 * r) ? "stable" : "UNSTABLE"}')
        echo "$problem courant=$c exit=$code steps=${steps:-?} L1_rho=${l1:-none} $ok"
        [ "$ok" = UNSTABLE ] && failed=yes
        [ "$ok" = stable ] && [ "$failed" = no ] && stable=$c
    done
    echo "$problem: largest stable Courant factor (below the first failure): $stable"
done
echo "# randomly perturbed lattices (sedov 2-D N=48 t_end=0.05): perturb, seed, result"
for pert in 0.1 0.3; do for seed in 1 2; do
    echo "perturb=$pert seed=$seed $(./build/sedov dim=2 N=48 t_end=0.05 perturb=$pert seed=$seed out=$out/run 2>&1 | tail -1 | cut -c1-160)"
done; done
echo "# conserved quantities over a long Sod run (t = 0.2, N = 400): relative energy drift"
./build/sod N=400 out=$out/long >/dev/null
awk '!/^#/{if(!e0)e0=$11; d=($11-e0)/e0; if(d<0)d=-d; if(d>m)m=d} END{print "max |dE/E| =", m}' $out/long/conserved.dat
echo "# deliberate NaN at step 50: the guard must stop the run with exit code 3"
rm -rf $out/nan
./build/sod N=400 dt_out=0.005 inject_nan_step=50 out=$out/nan; echo "exit code $?"; ls $out/nan
