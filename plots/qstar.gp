# plots/qstar.gp -- the disruption threshold Q*_RD against the combined radius R_C1 for the
# four targets (tests/qstar.sh, `make qstar`), like the seed's figure 4; open symbols: not
# bracketed by the runs (the universal law, remnant.hpp R6, from the nearest run).
# Usage: gnuplot -e "dir='output/qstar'" plots/qstar.gp
if (!exists("dir")) dir = 'output/qstar'
if (!exists("png")) png = 'plots/qstar.png'
set terminal pngcairo size 760,560 font ",11"
set output png
set logscale xy
set xlabel "R_{C1} [km]"
set ylabel "Q*_{RD} [J/kg]"
set key top left
set title "Disruption threshold at 3 km/s, 45 deg (Jutzi 2015 fig. 4)"
file = dir.'/qstar.dat'
label(c) = c == 1 ? "1 hydro" : c == 2 ? "2 friction" : c == 3 ? "3 friction + crushing" : "4 + cohesion"
plot for [c = 1:4] file u ($1 == c && $5 == 1 ? $3 * 1e-3 : 1/0):4 w lp lw 2 pt 7 lc c t label(c), \
     for [c = 1:4] file u ($1 == c && $5 == 0 ? $3 * 1e-3 : 1/0):4 w p pt 6 ps 1.5 lc c notitle
