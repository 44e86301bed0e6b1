# plots/tension.gp -- the bar pulled apart: stress against strain at each strain rate, and
# the peak stress against the strain rate (log-log) with the slopes of lecture note 07.
# Usage: gnuplot -e "dir='output/tension'" plots/tension.gp
if (!exists("dir")) dir = 'output/tension'
if (!exists("png")) png = 'plots/tension.png'
load 'plots/lib.gp'
m = real(param("weibull_m"))
count = int(system("awk '!/^#/ && $1 == 0' ".dir."/tension.dat | wc -l"))
rate0 = real(system("awk '!/^#/ && $1 == 0 {print $2; exit}' ".dir."/tension.dat"))
peak0 = real(system("awk '!/^#/ && $1 == 0 {print $7; exit}' ".dir."/tension.dat"))
first0 = real(system("awk '!/^#/ && $1 == 0 {print $6; exit}' ".dir."/tension.dat"))
rates = system("awk '!/^#/ && $1 == 0 {printf \"%.3g \", $2}' ".dir."/tension.dat")
N = int(system("awk '!/^#/ && $1 == 0 {print $3; exit}' ".dir."/tension.dat"))
law = param("growth_law")
set terminal pngcairo size 1200,500 font ",11"
set output png
set multiplot layout 1,2 title sprintf("Bar in tension, Weibull m = %g, N = %d, growth law %s: Grady-Kipp damage (src/physics/damage.hpp)", m, N, law)
set xlabel "strain [10^{-3}]"
set ylabel "mean stress sigma_{xx} [MPa]"
set key top right
# the runs of the rate study are run_00 ... in the order of tension.dat's study-0 rows
plot for [k=0:count-1] sprintf("%s/run_%02d/stress.dat", dir, k) u ($2*1e3):($3*1e-6) w l lw 2 \
     t sprintf("{/Symbol e}' = %s 1/s", word(rates, k + 1)), \
     first0*1e-6 w l dt 2 lw 2 lc rgb "black" t sprintf("first crack E {/Symbol e}_1 = %.1f MPa", first0*1e-6)
set logscale xy
set xlabel "strain rate [1/s]"
set ylabel "peak stress [MPa]"
set key top left
set fit quiet
set fit logfile "/dev/null"
f(x) = a + b*x
fit f(x) "< awk '!/^#/ && $1 == 0' ".dir."/tension.dat" u (log($2)):(log($7)) via a, b
plot "< awk '!/^#/ && $1 == 0' ".dir."/tension.dat" u 2:($7*1e-6) w p pt 7 ps 1.5 t "SPH", \
     exp(a)*x**b*1e-6 w l lw 2 t sprintf("fit: slope %.3f", b), \
     peak0*1e-6*(x/rate0)**(3.0/(m+3)) w l dt 2 lw 2 t "Grady-Kipp 3/(m+3)", \
     peak0*1e-6*(x/rate0)**(1.0/(m+1)) w l dt 3 lw 2 t "1/(m+1)", \
     first0*1e-6 w l dt 2 lw 2 lc rgb "black" t "first crack E {/Symbol e}_1"
unset multiplot
