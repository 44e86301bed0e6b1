#!/usr/bin/env bash
# tests/layers.sh -- the layers of src/ (part of make check). Each folder may include its own
# files and those of the folders before it in this list, never one after it, so that the
# includes only run down:
#   core      vectors, kernels, box, neighbours, the particles' fields, parameters, io, errors
#   eos       the equations of state and their parameter sets
#   physics   the modules (strength, friction, damage, porosity, gravity) and a material
#   sph       the pair loop: continuity, momentum, energy, viscosity, gradients
#   time      the leapfrog, the step criteria, block steps, gravity on its own step, the yield step
#   run       the driver: options, checks, rates, the run loop and its ways of stepping, output, restart
#   setup     lattices, balls, perturbations (core only)
#   compare   exact solutions, errors, fragments, the remnant
# Every quoted include in src/ names its folder ("core/vectors.hpp"), and the file exists.
# Prints the includes between folders (a drawing of the layers, as a table); exits 1 on an
# include that runs up or names no file.
set -uo pipefail
cd "$(dirname "$0")/.."
order=(core eos physics sph time run setup compare)
rank() { local i; for i in "${!order[@]}"; do [ "${order[$i]}" = "$1" ] && { echo "$i"; return; }; done; echo -1; }
bad=0
declare -A count
for file in src/*/*.hpp src/*/*.cpp; do
    from=$(basename "$(dirname "$file")")
    [ "$(rank "$from")" -ge 0 ] || { echo "layers: $file is in a folder that is not a layer"; bad=1; continue; }
    while read -r included; do
        to=${included%%/*}
        if [ "$to" = "$included" ] || [ ! -f "src/$included" ]; then
            echo "layers: $file includes \"$included\", which is not src/FOLDER/FILE"; bad=1; continue
        fi
        [ "$to" = "$from" ] && continue
        count[$from $to]=$(( ${count[$from $to]:-0} + 1 ))
        if [ "$(rank "$to")" -gt "$(rank "$from")" ]; then
            echo "layers: $file includes $included: $from may not include $to (an include that runs up)"; bad=1
        fi
    done < <(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$file")
done
for from in "${order[@]}"; do
    line=""
    for to in "${order[@]}"; do [ -n "${count[$from $to]:-}" ] && line="$line $to (${count[$from $to]})"; done
    printf 'layers: %-8s includes%s\n' "$from" "${line:- nothing outside itself}"
done
[ $bad -eq 0 ] && echo "layers: every include runs down"
exit $bad
