# plots/compaction.gp -- planar compaction of porous aluminium: pressure, density and
# distention through both plates (points), against the exact two-wave solution (lines,
# exact.dat: x >= 0 and its mirror image).
# Usage: gnuplot -e "dir='output/compaction'" plots/compaction.gp
if (!exists("dir")) dir = 'output/compaction'
if (!exists("png")) png = 'plots/compaction.png'
set terminal pngcairo size 1500,480 font ",11"
set output png
load 'plots/lib.gp'
t = header_time(dir.'/profile.dat')
u_p = real(param("u_piston"))
alpha_0 = real(param("alpha_0"))
set multiplot layout 1,3 title sprintf("Planar compaction (P-alpha, alpha_0 = %g, pistons at %g m/s) at t = %.3g {/Symbol m}s: SPH (points) and the exact precursor + compaction wave (lines)", alpha_0, u_p, t * 1e6)
set xlabel "x [mm]"
# the keys where no data lie: above the unshocked plates (P, rho), below alpha_0 (alpha)
set key top left
set ylabel "P [GPa]"
plot dir.'/profile.dat' u ($1*1e3):($4*1e-9) w p pt 7 ps 0.3 lc rgb "#d62728" t "SPH", \
     dir.'/exact.dat' u ($1*1e3):($4*1e-9) w l lw 2 lc rgb "black" t "exact", \
     dir.'/exact.dat' u (-$1*1e3):($4*1e-9) w l lw 2 lc rgb "black" notitle
set ylabel "rho [kg/m^3]"
plot dir.'/profile.dat' u ($1*1e3):3 w p pt 7 ps 0.3 lc rgb "#1f77b4" t "SPH", \
     dir.'/exact.dat' u ($1*1e3):3 w l lw 2 lc rgb "black" t "exact", \
     dir.'/exact.dat' u (-$1*1e3):3 w l lw 2 lc rgb "black" notitle
set key bottom left
set ylabel "distention alpha"
plot dir.'/profile.dat' u ($1*1e3):5 w p pt 7 ps 0.3 lc rgb "#2ca02c" t "SPH", \
     dir.'/exact.dat' u ($1*1e3):5 w l lw 2 lc rgb "black" t "exact", \
     dir.'/exact.dat' u (-$1*1e3):5 w l lw 2 lc rgb "black" notitle
unset multiplot
