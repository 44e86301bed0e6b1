# plots/gravity.gp -- static sphere: |a| and phi of direct summation against the analytic
# profile, and the rms force error of the tree against direct summation for each theta.
# Usage: gnuplot -e "dir='output/gravity'" plots/gravity.gp
if (!exists("dir")) dir = 'output/gravity'
if (!exists("png")) png = 'plots/gravity.png'
set terminal pngcairo size 1500,500 font ",11"
set output png
N = int(system("sed -n 's/.*N = \\([0-9]*\\).*/\\1/p;q' ".dir."/profile.dat"))
set multiplot layout 1,3 title sprintf("Self-gravity of a sphere of %d particles: direct summation and the Barnes-Hut tree", N)
set grid
set xlabel "r [R]"
set ylabel "|a| [G M / R^2]"
set key top right
plot dir.'/profile.dat' u 1:2 w p pt 7 ps 0.2 lc rgb "#1f77b4" t "direct summation", \
     dir.'/profile.dat' u 1:3 w p pt 7 ps 0.2 lc rgb "black" t "analytic"
set ylabel "phi [G M / R]"
set key bottom right
plot dir.'/profile.dat' u 1:4 w p pt 7 ps 0.2 lc rgb "#1f77b4" t "direct summation", \
     dir.'/profile.dat' u 1:5 w p pt 7 ps 0.2 lc rgb "black" t "analytic"
set logscale y
set format y "10^{%L}"
set xrange [0.2:1.1]
set xlabel "opening angle theta"
set ylabel "rms relative force error against direct"
set key top left
plot dir.'/tree.dat' u 1:2 w lp pt 7 lw 2 t "monopole", dir.'/tree.dat' u 1:4 w lp pt 5 lw 2 t "quadrupole"
unset multiplot
