#!/usr/bin/env bash
# tests/stress.sh -- `make stress`: Courant-number sweep on Sod and Sedov, with the global
# step, with individual steps and with the viscosity switch (largest stable factor),
# randomly perturbed initial lattices, and a run that deliberately produces a NaN to show
# the guard; for the solids a Courant sweep on the plate (with and without the viscosity
# switch) and the rings, the rings
# without artificial stress, and a plate run over 10 periods with its energy drift; for
# fracture a Courant sweep on the tension bar and on the basalt sphere, and a bar in which
# every particle cracks within a few steps (the step must not collapse); for porosity a
# Courant sweep on the compaction problem and on the gypsum sphere, and the steep pumice
# curve under strong pistons; for self-gravity a Courant sweep on the collapse and a chain
# of five restarts against the run that did not stop; the disruption: a Courant sweep of
# cases 1 and 4, and the target alone for ten times the impact run.
# Prints a table; exits 0 (it reports, it does not judge). Takes ~15 minutes.
set -uo pipefail
cd "$(dirname "$0")/.."
out=output/stress
mkdir -p $out
get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }
echo "# Courant sweep (C_cour = C_acc = C): a factor is stable if the run ends (exit 0) with"
echo "# L1_rho within 1.5x of its value at C = 0.1 (sod 1-D N=400; sedov 2-D N=48 t_end=0.05)"
echo "# (each with the global step, with individual steps, timestep=individual, and with the viscosity switch)"
for scheme in global individual switch; do for problem in sod sedov; do
    args="N=400"; [ $problem = sedov ] && args="dim=2 N=48 t_end=0.05"
    if [ $scheme = switch ]; then args="$args alpha_switch=true"; else args="$args timestep=$scheme"; fi
    stable=none reference="" failed=no
    for c in 0.1 0.2 0.3 0.5 0.7 1.0 1.5 2.0; do
        line=$(./build/$problem $args courant=$c accel_factor=$c out=$out/run 2>&1 | tail -1)
        code=${PIPESTATUS[0]}
        l1=$(echo "$line" | get L1_rho)
        steps=$(echo "$line" | get steps)
        [ -z "$reference" ] && reference=$l1
        ok=$(awk -v x="${l1:-nan}" -v r="${reference:-nan}" -v c="$code" \
             'BEGIN{print (c == 0 && x+0 == x && x <= 1.5 * r) ? "stable" : "UNSTABLE"}')
        echo "$problem $scheme courant=$c exit=$code steps=${steps:-?} L1_rho=${l1:-none} $ok"
        [ "$ok" = UNSTABLE ] && failed=yes
        [ "$ok" = stable ] && [ "$failed" = no ] && stable=$c
    done
    echo "$problem $scheme: largest stable Courant factor (below the first failure): $stable"
done; done
echo "# randomly perturbed lattices (sedov 2-D N=48 t_end=0.05): perturb, seed, result"
for pert in 0.1 0.3; do for seed in 1 2; do for scheme in global individual; do
    echo "perturb=$pert seed=$seed $scheme $(./build/sedov dim=2 N=48 t_end=0.05 perturb=$pert seed=$seed timestep=$scheme out=$out/run 2>&1 | tail -1 | cut -c1-160)"
done; done; done
echo "# conserved quantities over a long Sod run (t = 0.2, N = 400): relative energy drift"
./build/sod N=400 out=$out/long >/dev/null
awk '!/^#/{if(!e0)e0=$11; d=($11-e0)/e0; if(d<0)d=-d; if(d>m)m=d} END{print "max |dE/E| =", m}' $out/long/conserved.dat
echo "# deliberate NaN at step 50: the guard must stop the run with exit code 3"
rm -rf $out/nan
./build/sod N=400 dt_out=0.005 inject_nan_step=50 out=$out/nan; echo "exit code $?"; ls $out/nan
echo "# solids: Courant sweep (plate ny=5 Vf=0.01 t_end=0.35: period_err; rings dx=2e-3: whole, energy)"
for switch in false true; do for c in 0.1 0.2 0.3 0.5 0.7 1.0; do
    line=$(./build/plate ny=5 Vf=0.01 t_end=0.35 courant=$c accel_factor=$c alpha_switch=$switch out=$out/run 2>&1 | tail -1)
    echo "plate alpha_switch=$switch courant=$c exit=${PIPESTATUS[0]} steps=$(echo "$line" | get steps) period_err=$(echo "$line" | get period_err) energy_drift=$(echo "$line" | get energy_drift)"
done; done
for c in 0.1 0.2 0.3 0.5 0.7 1.0; do
    line=$(./build/rings dx=2e-3 t_end=3e-4 courant=$c accel_factor=$c out=$out/run 2>&1 | tail -1)
    echo "rings courant=$c exit=${PIPESTATUS[0]} steps=$(echo "$line" | get steps) whole=$(echo "$line" | get whole) closest_min_dx=$(echo "$line" | get closest_min_dx) energy_drift=$(echo "$line" | get energy_drift)"
done
echo "# rings (dx=1e-3) with and without artificial stress: the tensile instability must show without"
for eps in 0.3 0; do
    line=$(./build/rings stress_eps=$eps out=$out/run 2>&1 | tail -1)
    echo "rings stress_eps=$eps whole=$(echo "$line" | get whole) bodies_end=$(echo "$line" | get bodies_end) closest_min_dx=$(echo "$line" | get closest_min_dx) restitution=$(echo "$line" | get restitution)"
done
echo "# long plate run: 10 periods (ny=5, Vf=0.01, t_end=2.6 s), energy drift and period"
line=$(./build/plate ny=5 Vf=0.01 t_end=2.6 dt_out=0.26 out=$out/plate-long 2>&1 | tail -1)
echo "plate long: period_err=$(echo "$line" | get period_err) energy_drift=$(echo "$line" | get energy_drift) steps=$(echo "$line" | get steps)"
awk '!/^#/{if(!e0)e0=$11; d=($11-e0)/e0; if(d<0)d=-d; if(d>m)m=d} END{print "plate long: max |dE/E| =", m}' $out/plate-long/conserved.dat
echo "# cliff (a=1, n=12): Courant sweep; runout and the energy books"
for c in 0.1 0.2 0.3 0.5 0.7 1.0; do
    line=$(./build/cliff a=1 n=12 courant=$c accel_factor=$c out=$out/run 2>&1 | tail -1)
    echo "cliff courant=$c exit=${PIPESTATUS[0]} steps=$(echo "$line" | get steps) runout=$(echo "$line" | get runout) kinetic_left=$(echo "$line" | get kinetic_left) energy_drift=$(echo "$line" | get energy_drift)"
done
echo "# cliff with mu(I) at a large aspect ratio (a=6, n=12), against constant friction"
for law in inertial constant; do
    line=$(./build/cliff a=6 n=12 friction=$law out=$out/run 2>&1 | tail -1)
    echo "cliff a=6 friction=$law exit=${PIPESTATUS[0]} runout=$(echo "$line" | get runout) runout_lajeunesse=$(echo "$line" | get runout_lajeunesse) height=$(echo "$line" | get height) kinetic_left=$(echo "$line" | get kinetic_left)"
done
echo "# tension: Courant sweep with steps=10 (the Courant and damage limits set dt, not dt_max)"
for c in 0.1 0.2 0.3 0.5 0.7 1.0; do
    line=$(./build/tension steps=10 courant=$c accel_factor=$c out=$out/run 2>&1 | tail -1)
    echo "tension courant=$c exit=${PIPESTATUS[0]} steps=$(echo "$line" | get steps) slope=$(echo "$line" | get slope) peak_low_MPa=$(echo "$line" | get peak_low_MPa) peak_high_MPa=$(echo "$line" | get peak_high_MPa) resolution_spread=$(echo "$line" | get resolution_spread)"
done
echo "# tension: every particle cracks within a few steps (eps_dot = 1e5 and 1e6 1/s to 100 eps_1, 9 runs of"
echo "# at least 10 steps): the step must not collapse (exit 0; steps near 9 x 10)"
line=$(./build/tension rate_min=1e5 rate_max=1e6 rate_count=2 steps=10 strain_end=100 out=$out/crack 2>&1 | tail -1)
echo "tension cracking at once: exit=${PIPESTATUS[0]} steps=$(echo "$line" | get steps) peak_high_MPa=$(echo "$line" | get peak_high_MPa)"
awk '!/^#/ {printf "  run: eps_dot=%g N=%d steps=%d\n", $2, $3, $11}' $out/crack/tension.dat
echo "# nakamura (resolution 8, 20 us): Courant sweep, damaged fraction and energy drift"
for c in 0.1 0.3 0.5 0.7; do
    line=$(./build/nakamura resolution=8 t_end=2e-5 courant=$c accel_factor=$c out=$out/run 2>&1 | tail -1)
    echo "nakamura courant=$c exit=${PIPESTATUS[0]} steps=$(echo "$line" | get steps) largest_fraction=$(echo "$line" | get largest_fraction) damaged_fraction=$(echo "$line" | get damaged_fraction) energy_drift=$(echo "$line" | get energy_drift)"
done
echo "# compaction: Courant sweep (porous aluminium, N=400): the errors against the exact solution"
for c in 0.1 0.2 0.3 0.5 0.7 1.0; do
    line=$(./build/compaction courant=$c accel_factor=$c out=$out/run 2>&1 | tail -1)
    echo "compaction courant=$c exit=${PIPESTATUS[0]} steps=$(echo "$line" | get steps) U_e_err=$(echo "$line" | get U_e_err) U_c_err=$(echo "$line" | get U_c_err) rho_err=$(echo "$line" | get rho_err) energy_drift=$(echo "$line" | get energy_drift)"
done
echo "# the steep pumice curve (alpha_0 = 3) under strong pistons: the step must not collapse (exit 0);"
echo "# alpha_step 0.01 (default) and 0.001"
for up in 1000 3000; do for da in 0.01 0.001; do
    line=$(./build/compaction 'material=pumice_Spheral(matrix)' alpha_0=3 crush_curve=steep P_e=1e6 P_t=6.8e7 P_s=2.13e8 alpha_E=4.64 alpha_t=1.9 n1=12 n2=3 c_s=3387 c_e=1700 u_piston=$up alpha_step=$da out=$out/run 2>&1 | tail -1)
    echo "compaction steep u_piston=$up alpha_step=$da exit=${PIPESTATUS[0]} waves=$(echo "$line" | get waves) steps=$(echo "$line" | get steps) U_c_err=$(echo "$line" | get U_c_err) rho_err=$(echo "$line" | get rho_err) energy_drift=$(echo "$line" | get energy_drift)"
done; done
echo "# gypsum run 1 (resolution 10): Courant sweep"
for c in 0.15 0.3 0.5; do
    line=$(./build/gypsum resolution=10 courant=$c accel_factor=$c out=$out/run 2>&1 | tail -1)
    echo "gypsum courant=$c exit=${PIPESTATUS[0]} steps=$(echo "$line" | get steps) largest_fraction=$(echo "$line" | get largest_fraction) v_antipode=$(echo "$line" | get v_antipode) energy_drift=$(echo "$line" | get energy_drift)"
done
echo "# disruption (resolution 8, 800 s): Courant sweep of the fluid (case 1) and the porous cohesive target (case 4)"
for k in 1 4; do
    for c in 0.15 0.3 0.5; do
        line=$(./build/disruption case=$k resolution=8 courant=$c accel_factor=$c quiet=true out=$out/run 2>&1 | tail -1)
        echo "disruption case=$k courant=$c exit=${PIPESTATUS[0]} steps=$(echo "$line" | get steps) largest_remnant=$(echo "$line" | get largest_remnant) energy_drift=$(echo "$line" | get energy_drift) momentum_drift=$(echo "$line" | get momentum_drift)"
    done
done
echo "# disruption: the target alone (case 3, resolution 8) for 8000 s, 10 times the impact run: radius and central density"
line=$(./build/disruption case=3 impact=off resolution=8 t_end=8000 dt_out=1000 quiet=true out=$out/run 2>&1 | tail -1)
echo "disruption impact=off t_end=8000 exit=${PIPESTATUS[0]} radius_change=$(echo "$line" | get radius_change) central_density_change=$(echo "$line" | get central_density_change) energy_drift=$(echo "$line" | get energy_drift)"
echo "# collapse (n = 14, tree, kernel softening with its h-terms): Courant sweep, energy drift of W;"
echo "# then a chain of restarts (t = 0.5, 1.0, ..., 3.0 from each last snapshot) against one run: same bytes"
for c in 0.1 0.3 0.5 0.7; do
    line=$(./build/collapse n=14 courant=$c accel_factor=$c quiet=true out=$out/run 2>&1 | tail -1)
    echo "collapse courant=$c exit=${PIPESTATUS[0]} steps=$(echo "$line" | get steps) energy_drift_max=$(echo "$line" | get energy_drift_max) W_min=$(echo "$line" | get W_min)"
done
rm -rf $out/chain $out/whole
./build/collapse n=14 quiet=true out=$out/whole > /dev/null
./build/collapse n=14 quiet=true t_end=0.5 out=$out/chain > /dev/null
for k in 2 3 4 5 6; do
    ./build/collapse n=14 quiet=true t_end=$(awk -v k=$k 'BEGIN{print k * 0.5}') out=$out/chain \
        restart=$out/chain/snap_000$((k - 1)).dat > /dev/null
done
cmp -s $out/whole/snap_0006.dat $out/chain/snap_0006.dat && echo "restart chain: snap_0006 identical" || echo "restart chain: snap_0006 DIFFERS"
