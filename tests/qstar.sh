#!/usr/bin/env bash
# tests/qstar.sh -- `make qstar`: the disruption threshold Q*_RD against the combined radius
# R_C1 for the four targets of problems/disruption.cpp (Jutzi 2015, figure 4), and Q*_D of the
# intact basalt (case 5, Jutzi 2015 sec. 3.1) with its pressure-dependent yield (5) and von
# Mises' (5vm) against Benz & Asphaug 1999's fit, at 3 km/s and 45 degrees, target radii 1, 10
# and 100 km (QSTAR_SIZES), resolution 8 (QSTAR_RES), every projectile resolved by 3 spacings
# per radius (QSTAR_REFINE: disruption refine=, the target graded towards the impact site;
# 0: the target's lattice, the campaign before issue 28).
# Cases 1-4 search Q_R for M_lr/M_tot = 0.5 (Q*_RD); cases 5, 5vm search Q for M_lr/M_t = 0.5
# (Q*_D, Benz & Asphaug's definition), from a first guess at their fit.
#
# Per case, from the largest size down: a first run at the Q_R of the size before scaled as
# R^1.5 (the default impact, Q_R ~ 8.6e4 J/kg, at the largest), then steps of 3 in Q_R
# towards M_lr/M_tot = 0.5 until a pair of runs brackets it (at most 6 runs), and one
# geometric bisection of the bracket; the projectile's radius from Q_R = gamma/(1 + gamma)^2
# v^2/2, gamma = m_p/M_t, with R_p >= R_t/(4 res) (the smallest projectile the target's
# lattice resolves: its own lattice has 2 spacings per radius). Q*_RD is the Q_R where
# M_lr/M_tot crosses 0.5, interpolated linearly in log Q_R between the two runs that bracket
# it; where none do (the threshold is below the smallest projectile), the universal law
# (remnant.hpp R6) from the nearest run, flagged 0: then an upper bound. The run time scales
# with the size: t_end = 800 s R_t / 100 km (the same number of sound crossings; the
# remnant is measured by energy, not by waiting for the re-accumulation).
# Restartable: a run whose result.txt exists is not repeated (delete its directory to redo).
# Writes output/qstar/resR-refineN/qstar.dat (case R_t R_C1 Q*_RD bracketed cpu runs), the
# ratios Jutzi (2015) reports (friction over hydro, crushing over friction, cohesion over
# crushing, von Mises over pressure-dependent basalt, basalt over the fit) in ratios.txt
# beside it, and plots/qstar.png; the campaign's CPU seconds at the end. QSTAR_BIN: the
# disruption binary (default build/disruption; a copy keeps a rebuild out of a running campaign).
# QSTAR_CASES, QSTAR_SIZES: a campaign in parts (qstar.dat gathers every case its directory
# holds; a case's sizes are those of its last part). QSTAR_BESIDE: a second campaign's
# directory, drawn dashed in the plot (another resolution).
set -euo pipefail
cd "$(dirname "$0")/.."
cases=${QSTAR_CASES:-"1 2 3 4 5 5vm"}
sizes=${QSTAR_SIZES:-"1e3 1e4 1e5"}
res=${QSTAR_RES:-8}
refine=${QSTAR_REFINE:-3}
bin=${QSTAR_BIN:-./build/disruption}
out=output/qstar/res$res-refine$refine
mkdir -p "$out"
v=3000
basalt() { case $1 in 5*) return 0 ;; *) return 1 ;; esac; }
# Benz & Asphaug 1999's Q*_D [J/kg] of basalt at 3 km/s (tests/reference/01_qstar_disruption.dat):
# 1e-4 (3.5e7 (R/cm)^-0.38 + 0.3 rho[g/cm^3] (R/cm)^1.36), an awk function for every awk here
ba99_awk='function ba99(R,  r) {r = 100 * R; return 1e-4 * (3.5e7 * r^(-0.38) + 0.3 * 2.7 * r^1.36)}'
ba99() { awk -v R=$1 "$ba99_awk"' BEGIN {printf "%.4g", ba99(R)}'; }
get() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" "$2"; }

# one run: case, R_t, gamma (= m_p/M_t); prints "Q_R M_lr/M_tot cpu R_C1" from its result.txt
# (cases 5, 5vm: "Q M_lr/M_t cpu R_t")
run_one() {
    local c=$1 R_t=$2 gamma=$3
    local dir=$out/case$c/R$R_t/g$gamma
    if [ ! -f "$dir/result.txt" ]; then
        local R_p t_end
        R_p=$(awk -v R=$R_t -v g=$gamma 'BEGIN {printf "%.6g", R * g^(1/3)}')
        t_end=$(awk -v R=$R_t 'BEGIN {printf "%.6g", 800 * R / 1e5}')
        mkdir -p "$dir"
        "$bin" case=${c%vm} $( [ "$c" = 5vm ] && echo yield=von_mises ) R_t=$R_t R_p=$R_p \
            resolution=$res refine=$refine t_end=$t_end \
            dt_out=$(awk -v t=$t_end 'BEGIN {printf "%.6g", t / 4}') out=$dir quiet=true > "$dir.log" 2>&1
    fi
    if basalt $c; then
        echo "$(get Q $dir/result.txt) $(get largest_remnant_of_target $dir/result.txt) $(get cpu_s $dir/result.txt) $R_t"
    else
        echo "$(get Q_R $dir/result.txt) $(get largest_remnant $dir/result.txt) $(get cpu_s $dir/result.txt) $(get R_C1 $dir/result.txt)"
    fi
}

# gamma = m_p/M_t that gives Q_R at speed v (the small root of gamma/(1+gamma)^2 = 2 Q_R/v^2),
# kept within [(1/(4 res))^3, 0.6]: a projectile of at least a quarter of the target's spacing
# in radius (its own lattice then has 2 spacings per radius), and smaller than the target
# (cases 5, 5vm: Q = gamma v^2/2)
gamma_for() {
    awk -v Q=$1 -v v=$v -v res=$res -v specific=$(basalt $c && echo 1 || echo 0) 'BEGIN {q = 2 * Q / (v * v);
        if (specific) g = q; else {if (q > 0.2) q = 0.2; g = ((1 - 2 * q) - sqrt(1 - 4 * q)) / (2 * q)}
        if (g > 0.6) g = 0.6; low = (1 / (4 * res))^3; if (g < low) g = low; printf "%.4g", g}'
}

# the runs of one search, "Q_R M_lr cpu R_C1" a line, in $rows; a run at Q_R = $1
runs_at() { rows="$rows
$(run_one $c $R_t $(gamma_for $1))"; }
last_remnant() { echo "$rows" | tail -1 | cut -d' ' -f2; }
last_Q() { echo "$rows" | tail -1 | cut -d' ' -f1; }

campaign() {  # one case, every size from the largest: the rows of qstar.dat
    c=$1
    local previous_Q="" previous_R=""
    for R_t in $(for R in $sizes; do echo $R; done | sort -gr); do
        # the first guess: the size before scaled as R^1.5 (between the gravity regime's R^2
        # and the strength regime's fall), or the default impact (Q_R ~ 8.6e4 J/kg)
        local Q=${previous_Q:+$(awk -v Q=$previous_Q -v R=$R_t -v P=$previous_R 'BEGIN {print Q * (R / P)^1.5}')}
        Q=${Q:-8.6e4}
        basalt $c && Q=$(ba99 $R_t)  # Q*_D's search starts at the fit it is compared with
        rows=""
        runs_at $Q
        # steps of 3 in Q_R towards M_lr = 0.5 until it is bracketed, at most 6 runs, within
        # the projectile sizes gamma_for allows (then it is not bracketed: flagged)
        local side k=1 bracketed=0
        side=$(awk -v L=$(last_remnant) 'BEGIN {print (L > 0.5) ? 3 : 1/3}')
        while [ $k -lt 6 ]; do
            local Q_next next_side
            Q_next=$(awk -v Q=$(last_Q) -v s=$side 'BEGIN {print Q * s}')
            [ "$(gamma_for $Q_next)" = "$(gamma_for $(last_Q))" ] && break  # at a bound
            runs_at $Q_next
            k=$((k + 1))
            next_side=$(awk -v L=$(last_remnant) 'BEGIN {print (L > 0.5) ? 3 : 1/3}')
            if [ "$next_side" != "$side" ]; then bracketed=1; break; fi
        done
        # one geometric bisection of the bracket
        if [ $bracketed = 1 ]; then
            runs_at $(echo "$rows" | tail -2 | awk '{p = p == "" ? $1 : sqrt(p * $1)} END {print p}')
        fi
        echo "$rows" | sed '/^$/d' | sort -g | awk -v c=$c -v R=$R_t '
            {Q[NR] = $1; L[NR] = $2; cpu += $3; R_C1[NR] = $4}
            END {
                for (k = 1; k < NR; ++k) if ((L[k] - 0.5) * (L[k + 1] - 0.5) <= 0 && L[k] != L[k + 1]) {
                    w = (L[k] - 0.5) / (L[k] - L[k + 1]);
                    printf "%s %g %.4g %.4g 1 %.0f %d\n", c, R, R_C1[k], exp(log(Q[k]) + w * (log(Q[k + 1]) - log(Q[k]))), cpu, NR; exit }
                best = 1; for (k = 2; k <= NR; ++k) if ((L[k] - 0.5)^2 < (L[best] - 0.5)^2) best = k;
                l = L[best]; if (l > 0.95) l = 0.95; if (l < 0.05) l = 0.05;
                printf "%s %g %.4g %.4g 0 %.0f %d\n", c, R, R_C1[best], Q[best] / (2 * (1 - l)), cpu, NR }' | tee -a /dev/stderr
        previous_Q=$(tail -1 "$out/case$c.dat.partial" 2>/dev/null | cut -d' ' -f4)
        previous_R=$R_t
    done
}

start=$(date +%s)
# two cases at a time (one per core of the 2-core machine)
set -- $cases
lanes=("" "")
k=0
for c in "$@"; do lanes[$((k % 2))]="${lanes[$((k % 2))]} $c"; k=$((k + 1)); done
for lane in "${lanes[@]}"; do
    (for c in $lane; do campaign $c > "$out/case$c.dat.partial" && mv "$out/case$c.dat.partial" "$out/case$c.dat"; done) &
done
wait
# every case this directory holds (a campaign run in parts, QSTAR_CASES, gathers them all)
done_cases=$(for c in 1 2 3 4 5 5vm; do [ -f "$out/case$c.dat" ] && echo "$out/case$c.dat"; done)
{
    echo "# Q*_RD against R_C1 (tests/qstar.sh, resolution $res, refine $refine): case R_t[m] R_C1[m] Q*_RD[J/kg] bracketed(1)/universal-law(0) cpu_s runs"
    echo "# (cases 5, 5vm: R_t in the R_C1 column and Q*_D in the Q*_RD column, M_lr/M_t = 0.5 against Q)"
    cat $done_cases
} > "$out/qstar.dat"
cat "$out/qstar.dat"
awk "$ba99_awk"'
     !/^#/ {q[$1 " " $2] = $4; sizes[$2] = 1}
     END {print "# ratios of Q*_RD per size (Jutzi 2015: friction/hydro 5-10, crushing/friction 2-3, cohesion/crushing ~1 for R_t >= 1 km;";
          print "# basalt: von Mises / pressure-dependent within a few %, each against Benz & Asphaug 1999 fit)";
          for (R in sizes) {fit = ba99(R);
              printf "R_t=%s friction/hydro=%s crushing/friction=%s cohesion/crushing=%s basalt_vm/pressure=%s basalt/BA99=%s basalt_vm/BA99=%s\n", R,
              ratio(q["2 " R], q["1 " R]), ratio(q["3 " R], q["2 " R]), ratio(q["4 " R], q["3 " R]),
              ratio(q["5vm " R], q["5 " R]), ratio(q["5 " R], fit), ratio(q["5vm " R], fit)}}
     function ratio(a, b) {return (a > 0 && b > 0) ? sprintf("%.3g", a / b) : "n/a"}' "$out/qstar.dat" | tee "$out/ratios.txt"
total=$(cat $done_cases | awk '{s += $6} END {print s}')
echo "qstar: campaign CPU seconds (the runs of every case here) $total; wall $(( $(date +%s) - start )) s" | tee -a "$out/ratios.txt"
gnuplot -e "dir='$out'; dir2='${QSTAR_BESIDE:-}'" plots/qstar.gp && echo "plot: plots/qstar.png"
