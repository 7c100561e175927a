#!/bin/sh
# http.sh - HTTP throughput of `hhosim serve` with wrk on loopback, 32 connections, 2 threads:
# req/s and p99 latency of GET /healthz, POST /v1/break-even (defaults) and POST /v1/simulate
# on WLTC class 3b, summary only and with the full 1 Hz series. Figures: docs/http.md.
# Environment: BUILD_DIR (default build), DURATION (seconds per endpoint, default 10).
set -eu
. tests/lib/serve.sh
build=${BUILD_DIR:-build}
dur=${DURATION:-10}
work=$(mktemp -d)
pid=
trap '[ -n "$pid" ] && kill "$pid" 2>/dev/null; rm -rf "$work"' EXIT

# the access log costs one write(2) a request, as in production: keep it, in a file
HHOSIM=$build/hhosim hs_serve "$work" || true
[ -n "$base" ] || { echo "http.sh: the daemon did not start" >&2; exit 1; }

post() {   # post NAME BODY: a wrk script posting BODY as JSON
    printf 'wrk.method = "POST"\nwrk.body = [[%s]]\nwrk.headers["Content-Type"] = "application/json"\n' \
        "$2" >"$work/$1.lua"
}
post be '{}'
post sim_summary '{"cycle": "wltc-class3b", "output": {"time_series": false}}'
post sim_series '{"cycle": "wltc-class3b"}'

printf '%-44s %10s %10s %8s\n' endpoint req/s p99 errors
run() {   # run LABEL PATH [SCRIPT]
    label=$1
    path=$2
    shift 2
    wrk -t2 -c32 -d"${dur}s" --latency "$@" "$base$path" >"$work/wrk" 2>&1 || true
    rps=$(sed -n 's/^Requests\/sec: *//p' "$work/wrk")
    p99=$(sed -n 's/^ *99% *//p' "$work/wrk")
    bad=$(sed -n 's/^ *Non-2xx or 3xx responses: *//p' "$work/wrk")
    printf '%-44s %10s %10s %8s\n' "$label" "${rps:-?}" "${p99:-?}" "${bad:-0}"
}
run "GET /healthz" /healthz
run "POST /v1/break-even (defaults)" /v1/break-even -s "$work/be.lua"
run "POST /v1/simulate wltc-class3b, summary only" /v1/simulate -s "$work/sim_summary.lua"
run "POST /v1/simulate wltc-class3b, 1 Hz series" /v1/simulate -s "$work/sim_series.lua"
kill -TERM "$pid"
wait "$pid" || true
pid=
