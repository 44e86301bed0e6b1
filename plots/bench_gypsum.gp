# plots/bench_gypsum.gp -- make bench: the fragment distributions of the gypsum runs 1 and 2
# at R/dx = 15 and 20 (tests/bench.sh porosity), with the largest fragment of each experiment.
# Usage: gnuplot -e "dir='output/bench'; png='docs/plots/bench_gypsum.png'" plots/bench_gypsum.gp
if (!exists("dir")) dir = 'output/bench'
set terminal pngcairo size 800,600 font ",11"
if (!exists("png")) png = 'plots/bench_gypsum.png'
set output png
set logscale xy
set grid
set xlabel "m / M_t"
set ylabel "N(>= m)"
set xrange [1e-4:1]
set yrange [0.8:*]
set title "Porous gypsum: fragments at t_end (D < 1); arrows: the largest in the experiments"
set arrow from 0.377,1 to 0.377,3 lc rgb "#1f77b4" lw 2
set arrow from 0.281,1 to 0.281,3 lc rgb "#d62728" lw 2
plot dir.'/gypsum1-15-collins/fragments.dat' u 2:1 w steps lw 2 lc rgb "#1f77b4" t "run 1, R/dx = 15", \
     dir.'/gypsum1-20-collins/fragments.dat' u 2:1 w steps lw 2 dt 2 lc rgb "#1f77b4" t "run 1, R/dx = 20", \
     dir.'/gypsum2-15-collins/fragments.dat' u 2:1 w steps lw 2 lc rgb "#d62728" t "run 2, R/dx = 15", \
     dir.'/gypsum2-20-collins/fragments.dat' u 2:1 w steps lw 2 dt 2 lc rgb "#d62728" t "run 2, R/dx = 20"
