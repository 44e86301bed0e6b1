# plots/qstar.gp -- the disruption threshold Q*_RD against the combined radius R_C1 for the
# four targets (tests/qstar.sh, `make qstar`), like figure 4 of Jutzi (2015), and Q*_D of the
# intact basalt (case 5: pressure-dependent yield; 5vm: von Mises) against the target radius
# with Benz & Asphaug 1999's fit at 3 km/s; open symbols: not bracketed by the runs (the
# universal law, remnant.hpp R6, from the nearest run: an estimate). The paper's trends, from
# its ratios (its figure's values are not in tests/reference): friction 5-10 times the fluid
# (the grey band over case 1's curve), crushing 2-3 times friction (over case 2's).
# dir2 (optional): a second resolution's campaign, drawn dashed with squares.
# Usage: gnuplot -e "dir='output/qstar/res8-refine3'; dir2='output/qstar/res12-refine3'" plots/qstar.gp
if (!exists("dir")) dir = 'output/qstar/res8-refine3'
if (!exists("dir2")) dir2 = ''
if (!exists("png")) png = 'plots/qstar.png'
set terminal pngcairo size 900,640 font ",11"
set output png
set logscale xy
set xrange [0.5:200]
set format y "10^{%T}"
set xlabel "R_{C1} [km] (cases 1-4); R_t [km] (basalt)"
set ylabel "Q*_{RD} [J/kg] (cases 1-4); Q*_D [J/kg] (basalt)"
set key top left font ",10" spacing 1.1
res(d) = d[strstrt(d, 'res') + 3:strstrt(d, '-refine') - 1]
set title "Disruption threshold at 3 km/s, 45 deg (Jutzi 2015 fig. 4): R_t/dx = ".res(dir).(dir2 eq '' ? '' : " (solid) and ".res(dir2)." (dashed)")
file = dir.'/qstar.dat'
file2 = dir2 eq '' ? file : dir2.'/qstar.dat'
names = "1 2 3 4 5 5vm"
label(k) = k == 1 ? "1 hydro" : k == 2 ? "2 friction" : k == 3 ? "3 friction + crushing" : k == 4 ? "4 + cohesion" : k == 5 ? "5 basalt, pressure-dependent" : "5 basalt, von Mises"
is(k) = strcol(1) eq word(names, k)
colours = "#9400d3 #009e73 #56b4e9 #e69f00 #d01c1c #0033aa"
# Benz & Asphaug 1999, basalt at 3 km/s (tests/reference/01_qstar_disruption.dat), R in km
ba99(R) = 1e-4 * (3.5e7 * (1e5 * R)**(-0.38) + 0.3 * 2.7 * (1e5 * R)**1.36)
plot file u (is(1) ? $3 * 1e-3 : 1/0):(5 * $4):(10 * $4) w filledcurves fc rgb "#d8d8d8" fs transparent solid 0.6 t "Jutzi 2015: friction 5-10 x hydro", \
     file u (is(2) ? $3 * 1e-3 : 1/0):(2 * $4):(3 * $4) w filledcurves fc rgb "#c8e0c8" fs transparent solid 0.6 t "Jutzi 2015: crushing 2-3 x friction", \
     for [k = 1:6] file u (is(k) && $5 == 1 ? $3 * 1e-3 : 1/0):4 w lp lw 2 pt 7 lc rgb word(colours, k) t label(k), \
     for [k = 1:6] file u (is(k) && $5 == 0 ? $3 * 1e-3 : 1/0):4 w p pt 6 ps 1.5 lc rgb word(colours, k) notitle, \
     for [k = 1:(dir2 eq '' ? 0 : 6)] file2 u (is(k) && $5 == 1 ? $3 * 1e-3 : 1/0):4 w lp lw 1.5 dt 2 pt 4 ps 1.3 lc rgb word(colours, k) notitle, \
     ba99(x) w l dt 3 lw 2 lc rgb "black" t "Benz & Asphaug 1999 basalt fit (3 km/s)" noenhanced
