#!/usr/bin/env bash
# tests/movie.sh -- part of `make check`: `make movie-disruption` at a low resolution
# (R_t/dx = 4, to 60 s, a snapshot every 20 s) writes an animated GIF with one frame per
# snapshot (four), counted from the GIF's own blocks (tests/gif_frames.py). Writes only
# into a temporary directory.
set -uo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
if ! make -s movie-disruption ARGS='resolution=4 t_end=60 quiet=true' MOVIE_DIR="$tmp" MOVIE_RUN="$tmp" > "$tmp/log" 2>&1; then
    cat "$tmp/log"
    echo "movie: FAILED: make movie-disruption"
    exit 1
fi
snapshots=$(ls "$tmp"/disruption-movie/snap_*.dat | wc -l)
frames=$(python3 tests/gif_frames.py "$tmp/disruption.gif") || { echo "movie: FAILED: no readable GIF"; exit 1; }
if [ "$frames" -gt 1 ] && [ "$frames" -eq "$snapshots" ]; then
    echo "movie: make movie-disruption wrote $frames frames from $snapshots snapshots: ok"
else
    echo "movie: FAILED: $frames frames from $snapshots snapshots"
    exit 1
fi
