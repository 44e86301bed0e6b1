# plots/compaction_speeds.gp -- the compaction wave's speed U_c and the precursor's U_e against
# the piston speed u_p (lecture note 08, exercise 1): runs (points) over the exact solution (lines).
# Usage: gnuplot -e "data='output/exercises/08.1/speeds.dat'; png='...'" plots/compaction_speeds.gp
#        (tests/exercises.sh writes the data: make exercises)
if (!exists("data")) data = 'output/exercises/08.1/speeds.dat'
if (!exists("png")) png = 'output/exercises/08.1/speeds.png'
set terminal pngcairo size 800,560 font ",11"
set output png
set title "Porous aluminium (alpha_0 = 1.275), 400 particles per plate: wave speeds against the piston speed"
set xlabel "piston speed u_p [m/s]"
set ylabel "wave speed [m/s]"
set key bottom right
set yrange [0:*]
set grid
plot data u 1:5 w l lw 2 lc rgb "#888888" t "precursor U_e, exact", \
     data u 1:4 w p pt 6 ps 1.4 lc rgb "#888888" t "precursor U_e, SPH", \
     data u 1:3 w l lw 2 lc rgb "#d62728" t "compaction wave U_c, exact", \
     data u 1:2 w p pt 7 ps 1.2 lc rgb "#d62728" t "compaction wave U_c, SPH"
