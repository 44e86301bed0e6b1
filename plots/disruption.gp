# plots/disruption.gp -- the asteroid disruption (problems/disruption.cpp): for each case a
# cross-section through the impact plane (one lattice layer, 0 < z < h) at t_end coloured by
# density (top) and by damage (bottom; case 1 has none: its specific internal energy), like
# Jutzi (2015)'s figure 3, and the largest remnant M_lr/M_tot against time with the paper's value.
# Usage: gnuplot -e "dir='output/disruption'; cases='1 2 3 4'" plots/disruption.gp
#        (each case's run in dir/caseN)
if (!exists("dir")) dir = 'output/disruption'
if (!exists("cases")) cases = '4'
if (!exists("png")) png = 'plots/disruption.png'
n = words(cases)
paper(c) = c == 1 ? 0.10 : c == 2 ? 0.67 : 0.82   # Jutzi (2015)'s M_lr/M_tot, cases 1-4
name(c) = c == 1 ? "1, hydro" : c == 2 ? "2, friction" : c == 3 ? "3, crushing" : "4, cohesion"   # the paper's names
load 'plots/lib.gp'
last_snap(d) = sprintf("%s/snap_%04d.dat", d, int(system("ls ".d."/snap_*.dat | wc -l")) - 1)

set terminal pngcairo size 420 * (n + 1), 820 font ",10"
set output png
set multiplot layout 2, n + 1 title "Asteroid disruption: R_t = 100 km, R_p = 27 km, 3 km/s, 45 deg (Jutzi 2015 fig. 3)"
set palette defined (0 "#313695", 0.3 "#4575b4", 0.5 "#e6b800", 0.75 "#f46d43", 1 "#a50026")
unset key
do for [k = 1:n] {
    c = int(word(cases, k))
    d = sprintf("%s/case%d", dir, c)
    snap = last_snap(d)
    col_h = column_of(snap, "h")
    col_rho = column_of(snap, "rho")
    set size ratio -1
    set xrange [-250:350]
    set yrange [-300:300]
    set xlabel "x [km]"
    set ylabel "y [km]"
    set cbrange [*:*]
    set title sprintf("case %s at t = %.0f s: density [kg/m^3]", name(c), snapshot_time(snap))
    plot snap u ($4 > 0 && $4 < column(col_h) ? $2*1e-3 : 1/0):($3*1e-3):(column(col_rho)) w p pt 7 ps 0.5 lc palette
}
set size noratio
set autoscale x
set xlabel "t [s]"
set ylabel "M_{lr} / M_{tot}"
set yrange [0:1]
set key bottom right
set title "largest remnant (energy iteration) against time"
plot for [k = 1:n] sprintf("%s/case%s/remnant.dat", dir, word(cases, k)) u 1:2 w lp lw 2 pt 7 lc k t "case ".word(cases, k), \
     for [k = 1:n] paper(int(word(cases, k))) w l dt 2 lw 1 lc k t sprintf("Jutzi 2015, case %s", word(cases, k))
unset key
do for [k = 1:n] {
    c = int(word(cases, k))
    d = sprintf("%s/case%d", dir, c)
    snap = last_snap(d)
    col_h = column_of(snap, "h")
    col_D = column_of(snap, "damage")
    col_u = column_of(snap, "u")
    set size ratio -1
    set xrange [-250:350]
    set yrange [-300:300]
    set xlabel "x [km]"
    set ylabel "y [km]"
    if (col_D > 0) {
        set cbrange [0:1]
        set title sprintf("case %d at t = %.0f s: damage D", c, snapshot_time(snap))
        plot snap u ($4 > 0 && $4 < column(col_h) ? $2*1e-3 : 1/0):($3*1e-3):(column(col_D)) w p pt 7 ps 0.5 lc palette
    } else {
        set cbrange [*:*]
        set title sprintf("case %d at t = %.0f s: log10 u [J/kg] (no damage: a fluid)", c, snapshot_time(snap))
        plot snap u ($4 > 0 && $4 < column(col_h) ? $2*1e-3 : 1/0):($3*1e-3):(log10(column(col_u) + 1.0)) w p pt 7 ps 0.5 lc palette
    }
}
set size noratio
set xlabel "case"
set ylabel "M_{lr} / M_{tot}"
set yrange [0:1.05]
set xrange [0.5:4.5]
set xtics 1
set ytics 0.2
# the key below the axes, outside the plot, so that its samples are not read as cases
set key below horizontal
set title "largest remnant at t_{end} against Jutzi (2015)"
set style fill solid 0.6
plot sprintf("< for c in %s; do tail -1 %s/case$c/remnant.dat | awk -v c=$c '{print c, $2}'; done", cases, dir) u 1:2:(0.35) w boxes lc rgb "#1f77b4" t "SPH", \
     "< printf '1 0.10\\n2 0.67\\n3 0.82\\n4 0.82\\n'" u 1:2 w p pt 5 ps 2 lc rgb "black" t "Jutzi 2015"
unset multiplot
