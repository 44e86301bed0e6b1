# plots/qstar.gp -- the disruption threshold Q*_RD against the combined radius R_C1 for the
# four targets (tests/qstar.sh, `make qstar`), like the seed's figure 4, and Q*_D of the
# intact basalt (case 5: pressure-dependent yield; 5vm: von Mises) against the target radius
# with Benz & Asphaug 1999's fit at 3 km/s; open symbols: not bracketed by the runs (the
# universal law, remnant.hpp R6, from the nearest run: an estimate).
# Usage: gnuplot -e "dir='output/qstar/res8-refine3'" plots/qstar.gp
if (!exists("dir")) dir = 'output/qstar/res8-refine3'
if (!exists("png")) png = 'plots/qstar.png'
set terminal pngcairo size 820,600 font ",11"
set output png
set logscale xy
set xrange [0.5:200]
set xlabel "R_{C1} [km] (cases 1-4); R_t [km] (basalt)"
set ylabel "Q*_{RD} [J/kg] (cases 1-4); Q*_D [J/kg] (basalt)"
set key bottom right
set title "Disruption threshold at 3 km/s, 45 deg (Jutzi 2015 fig. 4; ".dir.")" noenhanced
file = dir.'/qstar.dat'
names = "1 2 3 4 5 5vm"
label(k) = k == 1 ? "1 hydro" : k == 2 ? "2 friction" : k == 3 ? "3 friction + crushing" : k == 4 ? "4 + cohesion" : k == 5 ? "5 basalt, pressure-dependent" : "5 basalt, von Mises"
# Benz & Asphaug 1999, basalt at 3 km/s (tests/reference/01_qstar_disruption.dat), R in km
ba99(R) = 1e-4 * (3.5e7 * (1e5 * R)**(-0.38) + 0.3 * 2.7 * (1e5 * R)**1.36)
plot for [k = 1:6] file u (strcol(1) eq word(names, k) && $5 == 1 ? $3 * 1e-3 : 1/0):4 w lp lw 2 pt 7 lc k t label(k), \
     for [k = 1:6] file u (strcol(1) eq word(names, k) && $5 == 0 ? $3 * 1e-3 : 1/0):4 w p pt 6 ps 1.5 lc k notitle, \
     ba99(x) w l dt 2 lw 2 lc rgb "black" t "Benz & Asphaug 1999 basalt fit (3 km/s)" noenhanced
