# plots/plate.gp -- plate tip displacement against time, with a sine of the analytic
# (thin-plate) period and the measured amplitude. Usage: gnuplot -e "dir='output/plate'" plots/plate.gp
if (!exists("dir")) dir = 'output/plate'
if (!exists("png")) png = 'plots/plate.png'
set terminal pngcairo size 1000,500 font ",11"
set output png
set title "Oscillating plate: tip displacement (SPH) and the analytic period"
set xlabel "t [s]"
set ylabel "tip y [m]"
set grid
plot dir.'/tip.dat' u 1:2 w l lw 2 lc rgb "#1f77b4" t "SPH tip", \
     dir.'/tip.dat' u 1:3 w l lw 1 dt 2 lc rgb "black" t "analytic period, same amplitude"
