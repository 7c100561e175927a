#!/bin/sh
# run.sh - run every benchmark: the bench/*.c programs built in $1/bench, then bench/*.sh.
set -eu
build=${1:-build}
for b in "$build"/bench/*; do
    [ -x "$b" ] || continue
    case $b in *.d) continue ;; esac
    echo "== $(basename "$b")"
    "$b"
done
for s in bench/*.sh; do
    [ "$s" = bench/run.sh ] && continue
    [ -f "$s" ] || continue
    echo "== $s"
    BUILD_DIR=$build sh "$s"
done
