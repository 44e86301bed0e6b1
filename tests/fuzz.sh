#!/usr/bin/env bash
# tests/fuzz.sh -- `make fuzz` (also run by `make stress`): a seeded fuzz of every problem
# binary with malformed and extreme input.
#
# Usage: bash tests/fuzz.sh [CASES [SEED]]      (defaults: 1200 cases, seed 1)
#        BIN=build-debug bash tests/fuzz.sh 300  (the sanitizer build of `make debug`)
#
# What it generates. Each binary's own `help` gives its keys, kinds and ranges. A case
# starts from a cheap base set-up of that binary (below) and changes one to three keys to
# a hostile value of the key's kind: NaN, inf, 1e400, -0, hexadecimal, huge and tiny
# numbers, the range's bounds and values just outside them, strings, empty values,
# 100 kB values, unicode digits, control characters; or it adds an unknown or repeated
# key, a word without '=', a parameter file that is a directory, a device, too large,
# binary, with a byte-order mark, with a repeated or an unknown key; or an output path
# that is a file, the null device, /proc, a symbolic-link loop, a name too long.
# Random choices come from bash's $RANDOM seeded with SEED (printed), so a seed repeats
# its cases.
#
# What it asserts, for every case:
#   exit 2 (refused input): a message on stderr and no file written;
#   exit 3 (a failed run): a message on stderr;
#   exit 0: a result line with no nan or inf in it;
#   never a signal, never exit 1 (an internal fault), never a hang past TIME_LIMIT s
#   (each run also gets max_cpu_s=5, so a long but legal run stops with exit 3).
# Prints the counts per binary and outcome, and every failing case with the command that
# repeats it; output/fuzz/report.txt keeps them. Exit 1 if any case fails.
set -uo pipefail
cd "$(dirname "$0")/.."
TIME_LIMIT=${TIME_LIMIT:-120}
BIN=${BIN:-build}  # where the binaries are (BIN=/elsewhere/build: fuzz another build, unbuilt)

# A cheap run of each binary, so that a case that is accepted ends in seconds.
base_args() {
    case $1 in
        sod) echo "N=64 t_end=0.05 dt_out=0.05" ;;
        sedov) echo "dim=2 N=16 t_end=0.05 dt_out=0.05" ;;
        plate) echo "ny=4 L=0.1 Vf=0.01 t_end=0.12 dt_out=0.12" ;;
        rings) echo "dx=4e-3 t_end=5e-5 dt_out=5e-5" ;;
        cliff) echo "n=4 t_tau=1" ;;
        collapse) echo "n=6 t_end=0.1 dt_out=0.1" ;;
        gravity) echo "N=200 thetas=0.5" ;;
        noh) echo "N=25 t_end=0.6 dt_out=0.6" ;;
        flyer) echo "N=40" ;;
        tension) echo "N=40 rate_count=2 steps=100" ;;
        nakamura) echo "resolution=6 t_end=5e-6 dt_out=5e-6" ;;
        compaction) echo "N=40" ;;
        gypsum) echo "resolution=6 t_end=4e-6 dt_out=4e-6" ;;
        disruption) echo "resolution=4 t_end=2 dt_out=2" ;;
        *) echo "" ;;
    esac
}

# --- one case: run it in its own directory and judge the ending ----------------------
if [ "${1:-}" = --case ]; then
    dir=$2
    binary=$(cat "$dir/binary")
    mapfile -t args < "$dir/args"
    mkdir -p "$dir/run"
    bin=$(realpath "$BIN")
    { ( cd "$dir/run" && exec timeout -s KILL "$TIME_LIMIT" "$bin/$binary" "${args[@]}" ) \
        > "$dir/stdout" 2> "$dir/stderr"; } 2>/dev/null  # (no "Killed" notice from bash)
    code=$?
    verdict=""
    case $code in
        0) line=$(grep '^result:' "$dir/stdout" | tail -1)
           if [ -z "$line" ]; then verdict="BAD no result line"
           elif echo "$line" | grep -qiE '=[-+]?(nan|inf)'; then verdict="BAD non-finite result"
           else verdict=ok; fi ;;
        2) if ! grep -q 'error:' "$dir/stderr"; then verdict="BAD refused without a message"
           elif [ -n "$(ls -A "$dir/run")" ]; then verdict="BAD refused but wrote $(ls -A "$dir/run" | head -3 | tr '\n' ' ')"
           else verdict=refused; fi ;;
        3) if grep -q 'error:' "$dir/stderr"; then verdict=failed-run; else verdict="BAD exit 3 without a message"; fi ;;
        137) verdict="BAD hang (killed after $TIME_LIMIT s)" ;;
        1) verdict="BAD exit 1 (internal fault): $(grep -m1 error: "$dir/stderr" | cut -c1-120)" ;;
        *) verdict="BAD exit $code$([ $code -gt 128 ] && echo " (signal $((code - 128)))")" ;;
    esac
    # a debug build (BIN=build-debug) reports memory errors and undefined behaviour here
    if grep -qE 'runtime error:|AddressSanitizer|LeakSanitizer' "$dir/stderr"; then
        verdict="BAD sanitizer: $(grep -m1 -E 'runtime error:|Sanitizer' "$dir/stderr" | cut -c1-120)"
    fi
    echo "$verdict" > "$dir/verdict"
    # the space a case used is given back unless it failed
    case $verdict in BAD*) ;; *) rm -rf "$dir/run" ;; esac
    exit 0
fi

cases=${1:-1200}
seed=${2:-1}
RANDOM=$seed
echo "fuzz: $cases cases, seed $seed (bash \$RANDOM), time limit $TIME_LIMIT s a case"
[ "$BIN" = build ] && { make -s all >/dev/null || exit 1; }
work=output/fuzz
rm -rf "$work"
mkdir -p "$work/inputs" "$work/cases"
inputs=$(cd "$work/inputs" && pwd)

# Hostile files and paths, made once.
printf 'N = 64\n' > "$inputs/good.par"
printf '\xEF\xBB\xBFN = 64\n' > "$inputs/bom.par"
printf 'N = 64\nN = 96\n' > "$inputs/twice.par"
printf 'no_such_key = 1\n' > "$inputs/unknown.par"
printf 'N 64\n' > "$inputs/noequals.par"
printf 'params = good.par\n' > "$inputs/nested.par"
head -c 4096 /dev/urandom > "$inputs/binary.par"
head -c 2000000 /dev/zero | tr '\0' '#' > "$inputs/huge.par"
mkdir -p "$inputs/dir.par" "$inputs/readonly"
chmod 555 "$inputs/readonly"
echo x > "$inputs/a-file"
ln -sf "$inputs/loop-b" "$inputs/loop-a"; ln -sf "$inputs/loop-a" "$inputs/loop-b"
long=$(head -c 100000 /dev/zero | tr '\0' '7')
longname=$(head -c 5000 /dev/zero | tr '\0' 'a')
param_files=("$inputs/good.par" "$inputs/bom.par" "$inputs/twice.par" "$inputs/unknown.par" "$inputs/noequals.par"
             "$inputs/nested.par" "$inputs/binary.par" "$inputs/huge.par" "$inputs/dir.par" /dev/zero /dev/null
             /dev/stdin "$inputs/missing.par" "$inputs/loop-a" "")
out_paths=("$inputs/a-file" /dev/null /proc/self /proc/self/newdir /sys/kernel "$inputs/loop-a" "$inputs/a-file/below"
           "$longname" "$inputs/readonly/out" "" "out/with space" "out/ünïcode")

pick() { local -n list=$1; echo "${list[RANDOM % ${#list[@]}]}"; }

# A hostile value for a key of the given `allowed` text (from help).
hostile_value() {
    local allowed=$1 default=$2 lo hi
    case $allowed in
        real*|integer*)
            lo=$(echo "$allowed" | sed -n 's/.*\[\([^,]*\), .*/\1/p; s/.*>=* \(.*\)/\1/p' | head -1)
            hi=$(echo "$allowed" | sed -n 's/.*, \([^]]*\)\].*/\1/p')
            local numbers=(nan NaN -nan inf -inf Infinity 1e400 -1e400 1e-400 -0 0 -1 1 0x10 0x1p4 0X1A 1e300 -1e300
                           1e-300 4.9e-324 9223372036854775808 -9223372036854775809 1000000000000000 2147483648
                           1e15 1e9 "$default" "$default$default" "+$default" "${default}e0" "${default}.0"
                           abc "" " " "1 2" 1e 1e+ -- + . 1,5 "1_000" "١٦" "１６" "$long" $'1\t2' "16abc" " 16" "16 ")
            [ -n "$lo" ] && numbers+=("$lo" "$(awk -v x="$lo" 'BEGIN{printf "%.17g", x - (x == 0 ? 1e-9 : (x < 0 ? -x : x) * 1e-9)}')")
            [ -n "$hi" ] && numbers+=("$hi" "$(awk -v x="$hi" 'BEGIN{printf "%.17g", x + (x == 0 ? 1e-9 : (x < 0 ? -x : x) * 1e-9)}')")
            # half the time a value inside the range: a bound, or drawn log-uniformly in it
            if [ $((RANDOM % 2)) = 0 ] && [ -n "$lo" ]; then
                local top=${hi:-1e6}
                numbers=("$lo" "$top" "$default" $(awk -v lo="$lo" -v hi="$top" -v r="$RANDOM" -v kind="${allowed%% *}" 'BEGIN {
                    srand(r); a = lo > 0 ? log(lo) : 0; b = hi > 0 ? log(hi) : 0
                    for (i = 0; i < 3; i++) { x = (lo > 0) ? exp(a + rand() * (b - a)) : lo + rand() * (hi - lo)
                        if (kind == "integer") printf "%d ", x; else printf "%.6g ", x } }'))
            fi
            pick numbers ;;
        "any text")
            local texts=("" " " "$long" "a,b" "0.5,x" "0.5,,0.7" ",0.5" "0,0.5" "0.05" "1.6" "0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5"
                         "nan" "inf" $'a\tb' "ünïcode" "0x0.8")
            pick texts ;;
        *)
            local first=${allowed%%|*}
            local choices=("" "${first^^}" " $first" "$first " "$first$first" "ünïcode" "$long" "${allowed//|/,}" "$first"
                           "1" "yes" "0" "none")
            pick choices ;;
    esac
}

binaries=()
for f in problems/*.cpp; do binaries+=("$(basename "$f" .cpp)"); done
declare -A keys allowed defaults
for b in "${binaries[@]}"; do
    help=$("$BIN/$b" help)
    keys[$b]=$(echo "$help" | awk 'NR > 1 {print $1}' | tr '\n' ' ')
    while IFS= read -r line; do
        key=$(echo "$line" | awk '{print $1}')
        allowed[$b.$key]=${line##*; allowed: }
        defaults[$b.$key]=$(echo "$line" | awk '{print $3}')
    done < <(echo "$help" | tail -n +2)
done

for ((k = 0; k < cases; k++)); do
    b=${binaries[k % ${#binaries[@]}]}
    dir=$work/cases/$k
    mkdir -p "$dir"
    echo "$b" > "$dir/binary"
    read -ra base <<< "$(base_args "$b")"
    read -ra names <<< "${keys[$b]}"
    declare -A set=()
    for a in "${base[@]}"; do set[${a%%=*}]=${a#*=}; done
    extra=()
    kind=$((RANDOM % 20))
    if [ $kind -lt 14 ]; then  # one to three keys get hostile values
        for ((m = 0; m <= RANDOM % 3; m++)); do
            key=${names[RANDOM % ${#names[@]}]}
            [ "$key" = out ] && continue
            set[$key]=$(hostile_value "${allowed[$b.$key]}" "${defaults[$b.$key]}")
        done
    elif [ $kind -lt 16 ]; then  # a parameter file
        extra+=("params=$(pick param_files)")
    elif [ $kind -lt 18 ]; then  # an output path
        set[out]=$(pick out_paths)
    else  # the shape of the command line
        forms=("no_such_key=1" "N" "=5" "==" "${names[0]}=${defaults[$b.${names[0]}]}" "help=1" "--N=5" "ünïcode=1")
        extra+=("$(pick forms)")
        [ $((RANDOM % 2)) = 0 ] && extra+=("${names[0]}=${defaults[$b.${names[0]}]}")
    fi
    [ -z "${set[out]+x}" ] && set[out]=out
    [[ " ${keys[$b]} " == *" max_cpu_s "* ]] && [ -z "${set[max_cpu_s]+x}" ] && set[max_cpu_s]=5
    : > "$dir/args"
    for key in "${!set[@]}"; do printf '%s=%s\n' "$key" "${set[$key]}" >> "$dir/args"; done
    for a in "${extra[@]}"; do printf '%s\n' "$a" >> "$dir/args"; done
    unset set
done

started=$(date +%s)
ls "$work/cases" | sort -n | xargs -P 2 -I{} bash tests/fuzz.sh --case "$work/cases/{}"
chmod 755 "$inputs/readonly"

report=$work/report.txt
{
    echo "# fuzz: $cases cases, seed $seed, $(( $(date +%s) - started )) s"
    echo "# binary refused failed-run ok BAD"
    # one line per case, "binary verdict", counted per binary
    for d in "$work"/cases/*; do printf '%s %s\n' "$(< "$d/binary")" "$(cut -d' ' -f1 "$d/verdict")"; done |
        awk '{n[$1 " " $2]++; b[$1]} END {for (x in b) printf "%s %d %d %d %d\n", x, n[x " refused"], n[x " failed-run"], n[x " ok"], n[x " BAD"]}' |
        sort | column -t
    bad=0
    for d in $(ls -d "$work"/cases/* | sort -t/ -k4 -n); do
        v=$(cat "$d/verdict")
        case $v in BAD*)
            bad=$((bad + 1))
            printf 'case %s: %s\n  build/%s' "$(basename "$d")" "$v" "$(cat "$d/binary")"
            while IFS= read -r a; do printf " '%s'" "${a:0:100}"; done < "$d/args"
            printf '\n' ;;
        esac
    done
    echo "fuzz: $bad failing case(s) of $cases"
} | tee "$report"
grep -q "^fuzz: 0 failing" "$report"
