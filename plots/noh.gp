# plots/noh.gp -- Noh implosion: particle densities and radial velocities against the exact
# solution. Usage: gnuplot -e "dir='output/noh'" plots/noh.gp
if (!exists("dir")) dir = 'output/noh'
if (!exists("png")) png = 'plots/noh.png'
set terminal pngcairo size 1200,500 font ",11"
set output png
load 'plots/lib.gp'
t = header_time(dir.'/profile.dat')
N = int(param("N"))
set multiplot layout 1,2 title sprintf("Noh implosion, N = %d, at t = %g: SPH particles (points) and the exact solution (line)", N, t)
set xlabel "r"
set key top right
set ylabel "density"
plot dir.'/profile.dat' u 1:2 w p pt 7 ps 0.2 lc rgb "#1f77b4" t "SPH", \
     dir.'/profile.dat' u 1:5 smooth unique w l lw 2 lc rgb "black" t "exact"
set ylabel "radial velocity"
set key bottom right
plot dir.'/profile.dat' u 1:3 w p pt 7 ps 0.2 lc rgb "#1f77b4" t "SPH", \
     dir.'/profile.dat' u 1:($1 < t / 3.0 ? 0 : -1) smooth unique w l lw 2 lc rgb "black" t sprintf("exact (t = %g)", t)
unset multiplot
