#!/usr/bin/env bash
# tests/gallery.sh -- `make gallery`: every problem run with its defaults (`make NAME`), its
# plot copied into docs/gallery/, the disruption's animation (`make movie-disruption`) beside
# them, and docs/gallery.md written: each plot with one line on what it shows and the lecture
# note that explains it; and the README's table of problems, with the default runs' headline
# numbers (between its markers). About 10 minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p docs/gallery
# name | caption (what the plot shows; the note that explains it)
captions=$(cat <<'TABLE'
sod|The Sod shock tube at t = 0.2: density, velocity, pressure and internal energy of every particle against the exact Riemann solution (lecture notes 01, 03).
sedov|The Sedov-Taylor blast in 3-D at t = 0.05: the particles' density (and its radial mean) and pressure against radius, with the similarity solution (lecture notes 01, 03).
noh|Noh's implosion in 2-D: the particles' density and radial velocity against radius, with the exact solution (shocked density 16) (lecture note 01).
flyer|A basalt plate hits a basalt plate at 4 km/s: density and normal stress through both plates, with the Rankine-Hugoniot state (lecture note 02).
plate|An elastic plate clamped at one end oscillates: the tip's displacement against time, with the period of thin-plate theory (lecture note 04).
rings|Two rubber rings collide: with artificial stress they rebound whole (top), without it they break up (bottom), coloured by sqrt(J2); the closest particle pair and the left ring's velocity against time (lecture note 04).
cliff|Granular columns of aspect ratio 0.5 to 3 collapse under gravity: the deposits, and the runout against the law of Lajeunesse et al. (2005) (lecture note 05).
gravity|A uniform particle sphere: the tree's acceleration and potential against the analytic ones, and the force error against theta (lecture note 06).
collapse|The Evrard collapse of a cold gas sphere under its own gravity: kinetic, thermal and potential energy and their sum against time (lecture note 06).
tension|A basalt bar pulled apart at strain rates 1e2-1e4 1/s: stress against strain, and the peak stress against rate with Grady & Kipp's slope (lecture note 07).
nakamura|A basalt sphere hit at 3.2 km/s and 30 degrees (Nakamura & Fujiwara 1991): damage through the cross-section at 10, 25 and 50 us, and the fragments' mass distribution (lecture note 07).
compaction|A piston drives a compaction wave into porous aluminium: pressure, density and distention against the exact two-wave solution, an elastic precursor and the compaction wave (lecture note 08).
gypsum|A porous gypsum sphere hit at 3.3 km/s (Okamoto & Arakawa 2009, run 1): damage and distention in the cross-section, and the fragment masses against the experiment's largest (lecture note 08).
disruption|Jutzi (2015)'s 100 km porous asteroid (case 4) after the impact: the cross-section's density and damage at 800 s, and the largest remnant against time with the paper's value (lecture note 09).
TABLE
)
# name | what | reference: the README's table of problems, whose last column, the headline
# numbers of the default run, headline() reads from its result line
problems_table=$(cat <<'TABLE'
sod|Sod shock tube, 1-D (`ARGS='dim=2'`, `'dim=3'`: planar)|exact Riemann solver
sedov|Sedov-Taylor blast, 3-D (`ARGS='dim=2'`: cylindrical)|similarity solution
noh|Noh implosion, 2-D (`ARGS='dim=3'`: spherical)|exact: shocked density 16 (2-D), 64 (3-D)
flyer|planar impact, basalt on basalt at 4 km/s, Tillotson EOS with strength|Rankine-Hugoniot jump conditions
plate|elastic plate clamped at one end, its first bending mode (`ARGS='ny=5'`: a 7 s run)|thin-plate theory, T = 0.254 s
rings|rubber rings collide and rebound, with and without artificial stress|stay whole; conservation
cliff|granular column collapse, a = 0.5, 1, 2, 3 (`CLIFF_A='2'`: one)|Lajeunesse et al. 2005 runout law
gravity|static particle sphere: direct summation and the tree, theta 0.3-1.0|analytic field; direct summation
collapse|Evrard collapse of a self-gravitating gas sphere, 3-D|energy conservation, analytic W(0)
tension|basalt bar pulled apart at 1e2-1e4 1/s, Weibull flaws|first crack E (kV)^(-1/m); Grady-Kipp slope 3/(m+3)
nakamura|basalt sphere hit at 3.2 km/s (Nakamura & Fujiwara 1991)|no published outcome: its change with resolution
compaction|piston into porous aluminium, P-alpha|exact two-wave solution
gypsum|porous gypsum sphere at 3.3 km/s (Okamoto & Arakawa 2009 run 1; `ARGS='run=2'`)|the experiment's largest fragment 0.377 (run 2: 0.281)
disruption|Jutzi (2015)'s 100 km porous asteroid, case 4 (`CASES='1 2 3 4'`)|Jutzi (2015): M_lr/M_tot 0.82
TABLE
)
# value KEY FILE [FORMAT]: KEY's value in the result line of FILE, printed with FORMAT
value() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" "$2" | head -1 | awk -v f="${3:-%.3g}" '{printf f, $1}'; }
percent() { value "$1" "$2" | awk -v d="${3:-1}" '{printf "%+." d "f%%", 100 * $1}'; }
headline() {  # the default run's headline numbers, from its result line
    local r=output/$1/result.txt
    case $1 in
        sod) echo "L1(rho) $(value L1_rho $r %.2e), L1(v) $(value L1_v $r %.2e), L1(P) $(value L1_P $r %.2e)" ;;
        sedov) echo "shock radius $(percent R_err $r), L1(rho) $(value L1_rho $r)" ;;
        noh) echo "shocked density $(percent rho_err $r), radius $(percent R_err $r)" ;;
        flyer) echo "rho $(percent rho_err $r 2), P $(percent P_err $r 2), shock speed $(percent U_err $r 2)" ;;
        plate) echo "period $(percent period_err $r), energy $(value energy_drift $r %.1e)" ;;
        rings) echo "$( [ "$(value whole $r %.0f)" = 1 ] && echo "both stay whole" || echo "a ring breaks"), restitution $(value restitution $r), energy $(value energy_drift $r %.1e)" ;;
        cliff) echo "runout $(for f in output/cliff/a*/result.txt; do percent runout_err $f; echo -n ' / '; done | sed 's| / $||') at a = 0.5 / 1 / 2 / 3" ;;
        gravity) echo "tree (theta 0.5) $(value tree_err_theta05 $r %.1e) rms, $(value speedup_theta05 $r %.0f)x faster than direct" ;;
        collapse) echo "energy $(value energy_drift_max $r %.1e) of W at most, W(0) $(percent W0_err $r)" ;;
        tension) echo "first crack $(value first_crack_err $r %.0e), rate slope $(value slope $r) (Grady-Kipp $(value slope_grady_kipp $r %.2f))" ;;
        nakamura) echo "largest fragment $(value largest_fraction $r) of the target, $(value fragments $r %.0f) fragments" ;;
        compaction) echo "precursor $(percent U_e_err $r), compaction wave $(percent U_c_err $r)" ;;
        gypsum) echo "largest fragment $(value largest_fraction $r) (experiment $(value largest_experiment $r))" ;;
        disruption) r=output/disruption/case4/result.txt; echo "M_lr/M_tot $(value largest_remnant $r) (Jutzi 2015: $(value paper_value $r))" ;;
    esac
}
problems=$(echo "$captions" | cut -d'|' -f1)
if [ "${1:-}" != table ]; then  # `bash tests/gallery.sh table`: only the README's table, from the runs on disk
for p in $problems; do
    make --no-print-directory "$p" > "output/gallery-$p.log" 2>&1 || { tail -5 "output/gallery-$p.log"; echo "gallery: make $p failed"; exit 1; }
    cp "plots/$p.png" "docs/gallery/$p.png"
    echo "gallery: $p"
done
make --no-print-directory movie-disruption > output/gallery-movie.log 2>&1
cp plots/disruption.gif docs/gallery/disruption.gif
{
    echo "# shatter: the gallery"
    echo
    echo "Every problem's plot at its defaults, written by \`make gallery\` (tests/gallery.sh) on $(date -u +%F)"
    echo "at revision $(git rev-parse --short HEAD). \`make NAME\` draws one of them again, into \`plots/NAME.png\`;"
    echo "the measured errors are in the [validation report](validation.md)."
    echo
    echo "## The asteroid disruption, animated"
    echo
    echo "![The disruption, one frame per 20 s](gallery/disruption.gif)"
    echo
    echo "\`make movie-disruption\`: Jutzi (2015)'s case 4 to 800 s, a frame every 20 s: the cross-section through"
    echo "the impact plane coloured by density (left) and damage (right). \`make movie-NAME\` does the same for"
    echo "gypsum, nakamura, rings, cliff and sedov (plots/NAME.gif)."
    echo
    echo "$captions" | while IFS='|' read -r p caption; do
        echo "## $p"
        echo
        echo "![$p](gallery/$p.png)"
        echo
        echo "\`make $p\`: $caption"
        echo
    done
} > docs/gallery.md
fi
{
    echo "| make | what | reference | at the default |"
    echo "|---|---|---|---|"
    echo "$problems_table" | while IFS='|' read -r p what reference; do
        echo "| \`make $p\` | $what | $reference | $(headline $p) |"
    done
} > output/gallery-problems.md
bash tests/readme_table.sh problems output/gallery-problems.md
echo "gallery: the table of problems in README.md${1:+ (from the runs on disk)}"; [ "${1:-}" = table ] || echo "gallery: docs/gallery.md"
