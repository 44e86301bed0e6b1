# plots/sedov.gp -- Sedov blast: particle densities and binned profile against the
# similarity solution. Usage: gnuplot -e "dir='output/sedov'" plots/sedov.gp
if (!exists("dir")) dir = 'output/sedov'
if (!exists("png")) png = 'plots/sedov.png'
set terminal pngcairo size 1200,500 font ",11"
set output png
load 'plots/lib.gp'
t = header_time(dir.'/profile.dat')
N = int(param("N"))
set multiplot layout 1,2 title sprintf("Sedov-Taylor blast, N = %d per side, at t = %g: SPH (points; density also binned) and the exact solution (line)", N, t)
set xrange [0:0.5]
set xlabel "r"
set ylabel "density"
set key top left
plot dir.'/profile.dat' u 1:2 every 3 w p pt 7 ps 0.2 lc rgb "#a0c4e8" t "SPH particles", \
     dir.'/radial.dat' u 1:2 w lp pt 7 ps 0.6 lw 2 lc rgb "#1f77b4" t "SPH binned", \
     dir.'/exact.dat' u 1:2 w l lw 2 lc rgb "black" t "exact"
set ylabel "pressure"
plot dir.'/profile.dat' u 1:4 every 3 w p pt 7 ps 0.2 lc rgb "#1f77b4" t "SPH particles", \
     dir.'/exact.dat' u 1:4 w l lw 2 lc rgb "black" t "exact"
unset multiplot
