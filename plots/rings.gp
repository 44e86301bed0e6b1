# plots/rings.gp -- colliding rings with artificial stress (top) and without (bottom):
# particles at four times coloured by sqrt(J2), and the closest particle pair and the
# rings' velocities against time. Usage (make rings runs both):
#   gnuplot -e "dir='output/rings'; dir_off='output/rings-no-stress'" plots/rings.gp
if (!exists("dir")) dir = 'output/rings'
if (!exists("dir_off")) dir_off = 'output/rings-no-stress'
if (!exists("png")) png = 'plots/rings.png'
set terminal pngcairo size 1750,700 font ",10"
set output png
frames = "0000 0004 0007 0010"
set multiplot layout 2,5 title "Colliding rubber rings: with artificial stress (top), without (bottom); colour sqrt(J2) [Pa]"
set size ratio -1
set xrange [-0.11:0.11]
set yrange [-0.07:0.07]
set xtics 0.04
set xlabel "x [m]"
set ylabel "y [m]"
set cbrange [0:2e6]
set palette rgbformulae 33,13,10
set colorbox horizontal user origin 0.35,0.925 size 0.3,0.012
do for [row = 1:2] {
  d = row == 1 ? dir : dir_off
  do for [k = 1:words(frames)] {
    f = d.'/snap_'.word(frames, k).'.dat'
    t = system("awk '/^# time/{print $4; exit}' ".f)
    set title sprintf("t = %.0f us", 1e6 * t)
    plot f u 2:3:18 w p pt 7 ps 0.15 lc palette notitle
  }
  set size noratio
  set xrange [*:*]
  set yrange [*:*]
  set xtics autofreq
  set xlabel "t [us]"
  set ylabel ""
  set title row == 1 ? "closest pair / dx" : "left ring velocity / c0"
  if (row == 1) {
    plot dir.'/rings.dat' u ($1*1e6):3 w l lw 2 t "with", dir_off.'/rings.dat' u ($1*1e6):3 w l lw 2 t "without"
  } else {
    plot dir.'/rings.dat' u ($1*1e6):4 w l lw 2 t "with", dir_off.'/rings.dat' u ($1*1e6):4 w l lw 2 t "without"
  }
  set xlabel "x [m]"
  set ylabel "y [m]"
  set xtics 0.04
  set size ratio -1
  set xrange [-0.11:0.11]
  set yrange [-0.07:0.07]
}
unset multiplot
