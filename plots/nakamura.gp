# plots/nakamura.gp -- the basalt sphere hit at 3.2 km/s: cross-sections (one lattice layer,
# 0 < z < h) coloured
# by damage at three times, and the cumulative mass distribution of the fragments at t_end.
# Usage: gnuplot -e "dir='output/nakamura'" plots/nakamura.gp
if (!exists("dir")) dir = 'output/nakamura'
if (!exists("png")) png = 'plots/nakamura.png'
last = int(system("ls ".dir."/snap_*.dat | wc -l")) - 1
set terminal pngcairo size 1200,1000 font ",11"
set output png
set multiplot layout 2,2 title "Nakamura and Fujiwara basalt sphere, 3.2 km/s at 30 deg: damage D (src/physics/damage.hpp)"
set cblabel "damage D"
set size ratio -1
set xrange [-45:45]
set yrange [-45:45]
set cbrange [0:1]
set palette defined (0 "#313695", 0.3 "#4575b4", 0.5 "#e6b800", 0.75 "#f46d43", 1 "#a50026")
set xlabel "x [mm]"
set ylabel "y [mm]"
unset key
shown = sprintf("%d %d %d", last/5, last/2, last)
do for [j=1:3] {
    snap = sprintf("%s/snap_%04d.dat", dir, int(word(shown, j)))
    t_us = real(system("awk '/^# time/ {printf \"%.3f\", $4 * 1e6}' ".snap))  # (gnuplot cannot read 1e-05)
    set title sprintf("t = %.0f us", t_us)
    plot snap u ($4 > 0 && $4 < $13 ? $2*1e3 : 1/0):($3*1e3):15 w p pt 7 ps 1.2 lc palette
}
set size noratio
set autoscale xy
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set xlabel "m / M_t"
set ylabel "N(>= m)"
set title "fragments at t_end (friends-of-friends over D < 1)"
plot dir.'/fragments.dat' u 2:1 w steps lw 2 lc rgb "#1f77b4"
unset multiplot
