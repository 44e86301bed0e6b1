#!/bin/bash
# same_results.sh -- every problem and scene on a short run, with two builds: are the result
# lines and the final snapshots the same? For a refactor that must not change the physics.
#   bash tests/same_results.sh OLD_BUILD_DIR NEW_BUILD_DIR [WORK_DIR]
# (e.g. a worktree of the last commit's build/ against this one's). Prints one line a run:
# "same" (result line, CPU figures left out, and last snapshot byte for byte), "round-off"
# (the last snapshot differs, its largest relative difference per column given), or
# "DIFFERENT" (the result line differs); exits 1 if any run is not "same".
# g++ contracts a * b + c into one rounding (FMA) where it inlines, so a change of where a
# function is inlined moves the last bits. To tell that round-off from a change of the
# physics, build both with `make all OPT='-O3 -march=native -DNDEBUG -ffp-contract=off'`:
# then a refactor that keeps the arithmetic gives "same" on every run.
set -u
old=$1 new=$2 work=${3:-output/same_results}
mkdir -p "$work"
runs=(
  "sod N=200" "sod dim=2 N=64 width=6 t_end=0.05" "sod dim=3 N=32 width=6 t_end=0.05"
  "sod N=200 timestep=individual" "sod N=200 alpha_switch=true balsara=true alpha_u=1 h_evolution=divergence kernel=wendland2 h_factor=1.6"
  "sod N=200 kernel=wendland4 h_factor=1.9 gradient=standard"
  "sedov dim=2 N=32 t_end=0.01" "sedov dim=3 N=12 t_end=0.01" "sedov dim=3 N=12 t_end=0.01 timestep=individual"
  "noh dim=2 N=30 t_end=0.4" "noh dim=3 N=24 t_end=0.6"
  "plate ny=4" "rings t_end=5e-5"
  "flyer N=60" "flyer N=60 strength=collins damage=0.3"
  "tension N=40 rate_max=2e5"
  "compaction N=60" "compaction N=60 pores=off"
  "collapse n=10 t_end=0.3" "collapse n=10 t_end=0.3 gravity=direct"
  "nakamura resolution=6 t_end=5e-6" "nakamura resolution=6 t_end=5e-6 fracture=off"
  "gypsum resolution=6 t_end=5e-6" "gypsum resolution=6 t_end=5e-6 strength=von_mises"
  "cliff n=6 t_tau=0.5" "cliff dim=3 n=6 t_tau=0.5"
  "disruption case=1 resolution=5 t_end=40 dt_out=20" "disruption case=2 resolution=5 t_end=40 dt_out=20"
  "disruption case=3 resolution=5 t_end=40 dt_out=20" "disruption case=4 resolution=5 t_end=40 dt_out=20"
  "disruption case=5 resolution=5 t_end=40 dt_out=20" "disruption case=5 yield=von_mises resolution=5 t_end=40 dt_out=20"
  "disruption case=4 resolution=5 t_end=40 dt_out=20 timestep=individual gravity_step=0.5"
  
)
# the result line without the figures that vary from run to run (CPU time and its rates)
steady() { tr ' ' '\n' | grep -v -E '^(cpu_s|updates_per_s|step_cpu_s|gravity_share|neighbour_share|hydro_share)=' | tr '\n' ' '; }
status=0
for k in "${!runs[@]}"; do
  run=${runs[$k]}; name=${run%% *}; args=${run#"$name"}
  lines=()
  for side in old new; do
    dir=$work/$k.$side; rm -rf "$dir"
    bin=$([ $side = old ] && echo "$old" || echo "$new")/$name
    line=$($bin $args out=$dir quiet=true 2>&1 | grep '^result:' | steady)
    lines+=("$line")
  done
  last_old=$(ls "$work/$k.old"/snap_*.dat 2>/dev/null | tail -1)
  last_new=$(ls "$work/$k.new"/snap_*.dat 2>/dev/null | tail -1)
  if [ "${lines[0]}" != "${lines[1]}" ] || [ -z "${lines[0]}" ]; then
    echo "DIFFERENT  $run"; echo "  old: ${lines[0]}"; echo "  new: ${lines[1]}"; status=1
  elif [ -n "$last_old" ] && ! cmp -s "$last_old" "$last_new"; then
    worst=$(paste -d' ' <(grep -v '^#' "$last_old") <(grep -v '^#' "$last_new") | awk '{
      n = NF / 2; for (c = 1; c <= n; ++c) { a = $c; b = $(c + n); d = a - b; if (d < 0) d = -d;
        s = (a < 0 ? -a : a) + (b < 0 ? -b : b); r = s > 0 ? 2 * d / s : 0; if (r > w) w = r } }
      END { printf "%.2g", w }')
    echo "round-off  $run  (last snapshot: largest relative difference $worst)"; status=1
  else
    echo "same       $run"
  fi
done
exit $status
