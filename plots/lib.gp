# plots/lib.gp -- what the plot scripts read from a run's output directory `dir`, in one place.
# Loaded by the scripts (load 'plots/lib.gp'; they run from the project's root, as make does).
#   param(key)          the value of `key` in dir/params.txt (the resolved parameters), as text
#   header_time(file)   t of a comparison file's first line, "# ... at t = T ..." (profile.dat)
#   snapshot_time(snap) t of a snapshot, its line "# time = T s"
#   column_of(snap, f)  the column of field f in a snapshot's legend "[NN f [unit]]" (0: none)
param(key) = system(sprintf("sed -n 's/^%s *= *\\([^ ]*\\).*/\\1/p' %s/params.txt", key, dir))
# (the times pass through awk's %e: gnuplot's real() refuses an exponent without a decimal
# point, as in 4e-05, which is how the snapshots print a round time)
header_time(file) = real(system("sed -n 's/.* at t = \\([^ ;]*\\).*/\\1/p;q' ".file." | awk '{printf \"%.10e\", $1}'"))
snapshot_time(snap) = real(system("sed -n 's/^# time = \\([^ ]*\\) s.*/\\1/p;3q' ".snap." | awk '{printf \"%.10e\", $1}'"))
column_of(snap, field) = int(system("awk '/^# \\[/ {for (i = 1; i <= NF; i++) if ($i == \"".field."\") c = substr($(i-1), 2)} END {print c + 0}' ".snap))
