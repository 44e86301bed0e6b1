# plots/cliff.gp -- granular column collapse: scaled deposit profiles at t = tau and at
# rest for each aspect ratio (like Jutzi 2015 fig. 1), and the runout and height against
# a with the experimental laws. Usage (make cliff runs the cases):
#   gnuplot -e "dir='output/cliff'; cases='0.5 1 2 3'" plots/cliff.gp
if (!exists("dir")) dir = 'output/cliff'
if (!exists("cases")) cases = '0.5 1 2 3'
if (!exists("png")) png = 'plots/cliff.png'
set terminal pngcairo size 1500,500 font ",11"
set output png
set multiplot layout 1,3 title "Granular column collapse (2-D, D = 1, Y = mu P): SPH against the experimental laws"
set xlabel "x / L0"
set ylabel "height / H0"
set key top right
set grid
set title "profiles at t = tau (dashed) and at rest (solid)"
plot for [k = 1:words(cases)] dir.'/a'.word(cases, k).'/profile.dat' u 1:3 w l lw 2 lc k t 'a = '.word(cases, k), \
     for [k = 1:words(cases)] dir.'/a'.word(cases, k).'/profile.dat' u 1:2 w l lw 1 dt 2 lc k notitle
# result lines: take a value by its key
val(key) = sprintf("< awk '{for (i = 1; i <= NF; i++) if ($i ~ /^%s=/) {split($i, s, \"=\"); a = s[2]} for (i = 1; i <= NF; i++) if ($i ~ /^a=/) {split($i, t, \"=\"); print t[2], a}}' %s/runout.dat", key, dir)
set title "runout (L_{inf} - L0)/L0"
set xlabel "a = H0 / L0"
set ylabel "(L_{inf} - L0) / L0"
set key top left
set xrange [0:3.2]
lube(a) = a < 2.3 ? 1.2 * a : 1.9 * a**(2.0/3)
laj(a) = a < 3.0 ? 1.8 * a : 2.3 * a**(2.0/3)
lsp(a) = a < 7.0 ? 2.2 * a : 3.9 * a**0.7
plot val("runout") u 1:2 w p pt 7 ps 1.5 lc rgb "#d62728" t "SPH", \
     laj(x) w l lw 2 lc rgb "black" t "Lajeunesse 2005", \
     lube(x) w l lw 2 dt 2 lc rgb "black" t "Lube 2005", \
     lsp(x) w l lw 1 dt 3 lc rgb "#555555" t "Lagree 2011, mu(I)"
set title "final height H_{inf} / L0"
set ylabel "H_{inf} / L0"
hlaw(a) = a < 1.15 ? a : a**0.4
set key bottom right
plot val("height") u 1:2 w p pt 7 ps 1.5 lc rgb "#d62728" t "SPH", hlaw(x) w l lw 2 lc rgb "black" t "a (a < 1.15), a^{0.4}"
unset multiplot
