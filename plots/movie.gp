# plots/movie.gp -- `make movie-NAME`: every snapshot of a run drawn as one frame of an animated
# GIF (gnuplot's gif terminal): the particles, in 3-D the slab of one smoothing length through
# the middle (as plots/disruption.gp draws its cross-section), coloured by density (left) and by
# damage (right; by the speed |v| where the run has no damage), with the time
# in the title. The frames are the snapshots the run wrote, so the run is not repeated.
# Usage: gnuplot -e "dir='output/disruption-movie'; gif='plots/disruption.gif'" plots/movie.gp
#        optional: title='disruption' (default: dir), scale=1e-3; unit='km' (axes), zoom=1.6
#        (the view against the first frame's extent), delay=12 (1/100 s per frame)
if (!exists("dir")) dir = 'output/disruption-movie'
if (!exists("gif")) gif = 'plots/movie.gif'
if (!exists("scale")) scale = 1.0
if (!exists("unit")) unit = 'm'
if (!exists("zoom")) zoom = 1.6
if (!exists("delay")) delay = 12
if (!exists("title")) title = dir
load 'plots/lib.gp'
snap(i) = sprintf("%s/snap_%04d.dat", dir, i)
frames = int(system("ls ".dir."/snap_*.dat | wc -l"))
if (frames < 1) { print "movie.gp: no snapshots in ".dir; exit status 1 }
dim = int(system("sed -n 's/^# dim = //p;4q' ".snap(0)))
col_rho = column_of(snap(0), "rho")
col_h = column_of(snap(0), "h")
col_damage = column_of(snap(0), "damage")
col_vx = column_of(snap(0), "v_x")
col_vz = column_of(snap(0), "v_z")
speed(vx, vy, vz) = sqrt(vx**2 + vy**2 + vz**2)
right(dummy) = col_damage > 0 ? column(col_damage) : speed(column(col_vx), column(col_vx + 1), col_vz > 0 ? column(col_vz) : 0)
right_name = col_damage > 0 ? "damage" : "speed [m/s]"

# The view is fixed by the first frame, the density's colours by the first and the last, so
# that the frames compare.
stats snap(0) u 2:3 nooutput
x_mid = 0.5 * (STATS_min_x + STATS_max_x)
y_mid = 0.5 * (STATS_min_y + STATS_max_y)
span = 0.5 * zoom * (STATS_max_x - STATS_min_x > STATS_max_y - STATS_min_y ? STATS_max_x - STATS_min_x : STATS_max_y - STATS_min_y)
z_mid = 0.0
if (dim == 3) { stats snap(0) u 4 nooutput; z_mid = 0.5 * (STATS_min + STATS_max) }
in_view(z, h) = dim < 3 || abs(z - z_mid) < 0.5 * h
stats snap(0) u (column(col_rho)) nooutput
rho_min = STATS_min
rho_max = STATS_max
stats snap(frames - 1) u (column(col_rho)) nooutput
rho_min = STATS_min < rho_min ? STATS_min : rho_min
rho_max = STATS_max > rho_max ? STATS_max : rho_max
if (rho_max <= rho_min) rho_max = 1.01 * rho_min + 1e-30

set terminal gif animate delay delay size 1000, 470 font "DejaVuSans,10"
set output gif
set size ratio -1
set xrange [(x_mid - span) * scale:(x_mid + span) * scale]
set yrange [(y_mid - span) * scale:(y_mid + span) * scale]
set xlabel "x [".unit."]"
set ylabel "y [".unit."]"
set palette defined (0 "#313695", 0.3 "#4575b4", 0.5 "#e6b800", 0.75 "#f46d43", 1 "#a50026")
unset key
do for [i = 0:frames - 1] {
    s = snap(i)
    set multiplot layout 1, 2 title sprintf("%s: t = %.4g s (frame %d of %d)", title, snapshot_time(s), i + 1, frames)
    set title "density [kg/m^3]"
    set cbrange [rho_min:rho_max]
    plot s u (in_view(dim == 3 ? $4 : 0, column(col_h)) ? $2 * scale : 1/0):($3 * scale):(column(col_rho)) w p pt 7 ps 0.5 lc palette
    set title right_name
    if (col_damage > 0) {
        set cbrange [0:1]
    } else {
        set cbrange [0:*]
    }
    plot s u (in_view(dim == 3 ? $4 : 0, column(col_h)) ? $2 * scale : 1/0):($3 * scale):(right(0)) w p pt 7 ps 0.5 lc palette
    unset multiplot
}
set output
print sprintf("movie: %s (%d frames)", gif, frames)
