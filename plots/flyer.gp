# plots/flyer.gp -- planar impact: density and normal stress through both plates, against
# the Rankine-Hugoniot state (the dashed lines, from the profile's header).
# Usage: gnuplot -e "dir='output/flyer'" plots/flyer.gp
if (!exists("dir")) dir = 'output/flyer'
if (!exists("png")) png = 'plots/flyer.png'
rho_exact = real(system("sed -n 's/.*rho = \\([^,]*\\),.*/\\1/p' ".dir."/profile.dat"))
sigma_exact = real(system("sed -n 's/.*sigma_xx = \\([^,]*\\),.*/\\1/p' ".dir."/profile.dat"))
set terminal pngcairo size 1200,500 font ",11"
set output png
load 'plots/lib.gp'
t = header_time(dir.'/profile.dat')
v = real(param("v_impact"))
set multiplot layout 1,2 title sprintf("Flyer plate (basalt on basalt at %g km/s) at t = %.3g {/Symbol m}s: SPH (points) and the jump conditions (dashed)", v * 1e-3, t * 1e6)
set xlabel "x [mm]"
set key bottom center
set ylabel "density [kg/m^3]"
plot dir.'/profile.dat' u ($1*1e3):3 w p pt 7 ps 0.4 lc rgb "#1f77b4" t "SPH", \
     rho_exact w l dt 2 lw 2 lc rgb "black" t "Rankine-Hugoniot"
set ylabel "normal stress sigma_{xx} [GPa]"
set key center center
plot dir.'/profile.dat' u ($1*1e3):($5*1e-9) w p pt 7 ps 0.4 lc rgb "#d62728" t "SPH", \
     sigma_exact*1e-9 w l dt 2 lw 2 lc rgb "black" t "Rankine-Hugoniot"
unset multiplot
