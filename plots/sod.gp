# plots/sod.gp -- Sod tube: particles over the exact Riemann solution.
# Usage: gnuplot -e "dir='output/sod'" plots/sod.gp     (make sod does this)
if (!exists("dir")) dir = 'output/sod'
if (!exists("png")) png = 'plots/sod.png'
set terminal pngcairo size 1200,900 font ",11"
set output png
load 'plots/lib.gp'
t = header_time(dir.'/profile.dat')
N = int(system("awk '!/^#/' ".dir."/profile.dat | wc -l"))
set multiplot layout 2,2 title sprintf("Sod shock tube at t = %g: SPH particles (points, %d in [0, 1]) and the exact solution (line)", t, N)
set xrange [0:1]
set xlabel "x"
# each key where its panel has no data: top right over the unshocked right state (density,
# pressure), top left over the resting left state (velocity, energy)
set key top right
set ylabel "density"
plot dir.'/profile.dat' u 1:2 w p pt 7 ps 0.4 lc rgb "#1f77b4" t "SPH", \
     dir.'/exact.dat' u 1:2 w l lw 2 lc rgb "black" t "exact"
set key top left
set ylabel "velocity"
plot dir.'/profile.dat' u 1:3 w p pt 7 ps 0.4 lc rgb "#1f77b4" t "SPH", \
     dir.'/exact.dat' u 1:3 w l lw 2 lc rgb "black" t "exact"
set key top right
set ylabel "pressure"
plot dir.'/profile.dat' u 1:4 w p pt 7 ps 0.4 lc rgb "#1f77b4" t "SPH", \
     dir.'/exact.dat' u 1:4 w l lw 2 lc rgb "black" t "exact"
set key top left
set ylabel "specific internal energy"
plot dir.'/profile.dat' u 1:5 w p pt 7 ps 0.4 lc rgb "#1f77b4" t "SPH", \
     dir.'/exact.dat' u 1:5 w l lw 2 lc rgb "black" t "exact"
unset multiplot
