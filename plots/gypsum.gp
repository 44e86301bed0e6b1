# plots/gypsum.gp -- a porous gypsum sphere hit at 3.3 km/s: a cross-section (one lattice
# layer, 0 < z < h) coloured by damage and by the distention at t_end, and the cumulative
# mass distribution of the fragments against the experiment's largest (Jutzi 2015, fig. 2).
# Usage: gnuplot -e "dir='output/gypsum'" plots/gypsum.gp
if (!exists("dir")) dir = 'output/gypsum'
if (!exists("png")) png = 'plots/gypsum.png'
last = int(system("ls ".dir."/snap_*.dat | wc -l")) - 1
snap = sprintf("%s/snap_%04d.dat", dir, last)
t_us = real(system("awk '/^# time/ {printf \"%.3f\", $4 * 1e6}' ".snap))  # (gnuplot cannot read 1e-05)
load 'plots/lib.gp'
col_h = column_of(snap, "h")
col_D = column_of(snap, "damage")
col_a = column_of(snap, "distention")
largest = real(system("sed -n 's/.*experiment m_l\\/M_t = \\([0-9.]*\\).*/\\1/p' ".dir."/fragments.dat"))
set terminal pngcairo size 1500,480 font ",11"
set output png
set multiplot layout 1,3 title sprintf("Porous gypsum sphere (Okamoto and Arakawa 2009), t = %.0f us: P-alpha + Collins + Grady-Kipp", t_us)
set size ratio -1
set xrange [-20:20]
set yrange [-20:20]
set xlabel "x [mm]"
set ylabel "y [mm]"
unset key
set palette defined (0 "#313695", 0.3 "#4575b4", 0.5 "#e6b800", 0.75 "#f46d43", 1 "#a50026")
set cbrange [0:1]
set title "damage D"
plot snap u ($4 > 0 && $4 < column(col_h) ? $2*1e3 : 1/0):($3*1e3):(column(col_D)) w p pt 7 ps 1.0 lc palette
set cbrange [*:*]
set title "distention alpha (crushed: low)"
plot snap u ($4 > 0 && $4 < column(col_h) ? $2*1e3 : 1/0):($3*1e3):(column(col_a)) w p pt 7 ps 1.0 lc palette
set size noratio
set autoscale xy
set logscale xy
set xrange [1e-4:1]
set yrange [0.8:*]
set xlabel "m / M_t"
set ylabel "N(>= m)"
set key bottom left
set title "fragments (friends-of-friends over D < 1)"
set arrow from largest, graph 0 to largest, graph 1 nohead dt 2 lw 2 lc rgb "black"
plot dir.'/fragments.dat' u 2:1 w steps lw 2 lc rgb "#1f77b4" t "SPH", 1/0 w l dt 2 lw 2 lc rgb "black" t "experiment: largest"
unset multiplot
