#!/bin/sh
# tls.sh - `hhosim serve --tls-cert FILE --tls-key FILE` (libmicrohttpd's GnuTLS): a
# self-signed certificate made here with openssl, HTTPS requests verified against it, the
# same answer as the command line, TLS with a bearer token, plain HTTP to the TLS port
# failing cleanly (and the daemon unharmed), bad key material refused at start.
# For tests/run.sh: one PASS:/FAIL: line per check.
set -u
. tests/lib/serve.sh
hs_suite
ok() { echo "PASS: tls: $1"; }
ko() { echo "FAIL: tls: $1"; }
check() {
    name=$1
    shift
    if "$@"; then ok "$name"; else ko "$name"; fi
}
if ! command -v openssl >/dev/null; then
    ko "openssl is needed to make the test certificate (tools/deps.sh install test)"
    exit 1
fi

# a P-256 self-signed certificate for 127.0.0.1, valid one day
openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 1 \
    -subj /CN=127.0.0.1 -addext 'subjectAltName=IP:127.0.0.1,DNS:localhost' \
    -keyout "$work/key.pem" -out "$work/cert.pem" >"$work/openssl.log" 2>&1 ||
    { ko "openssl req"; cat "$work/openssl.log"; exit 1; }
# a second key that does not match the certificate
openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:prime256v1 -out "$work/other.pem" \
    >/dev/null 2>&1

start() {   # start FLAGS...: sets pid and base
    hs_serve "$work" "$@"
}
stop() {
    kill -TERM "$pid"
    wait "$pid"
    rc=$?
    pid=
    return $rc
}

if ! start --tls-cert "$work/cert.pem" --tls-key "$work/key.pem"; then
    ko "the daemon did not start with TLS"
    cat "$work/log"
    exit 1
fi
check "the listening line names https://" sh -c "case '$base' in https://127.0.0.1:*) ;; *) false ;; esac"
port=${base##*:}
tls="curl -s -m 10 --cacert $work/cert.pem"

$tls -o "$work/h.json" -w '%{http_code} %{ssl_verify_result}' "$base/healthz" >"$work/h.code" 2>&1
check "GET /healthz over TLS, certificate verified: 200" [ "$(cat "$work/h.code")" = "200 0" ]
check "its body" sh -c "jq -e '.status == \"ok\"' '$work/h.json' >/dev/null"

req='{"cycle":"nedc","output":{"time_series":false}}'
$tls -H 'Content-Type: application/json' -d "$req" "$base/v1/simulate" >"$work/sim.http"
printf '%s' "$req" | "$HHOSIM" simulate - >"$work/sim.cli" 2>/dev/null
check "POST /v1/simulate over TLS: byte-identical to the command line" cmp -s "$work/sim.http" "$work/sim.cli"

$tls -o /dev/null -o /dev/null -w '%{http_code} %{num_connects}\n' "$base/healthz" "$base/v1/cycles" \
    >"$work/ka" 2>&1
check "keep-alive over TLS: two requests, one connection" [ "$(tr '\n' ' ' <"$work/ka")" = "200 1 200 0 " ]

curl -s -m 10 -o /dev/null "$base/healthz" 2>/dev/null
check "without the CA the self-signed certificate is rejected by the client" [ $? -eq 60 ]

# plain HTTP to the TLS port: the handshake fails, the connection closes, quickly
t0=$(date +%s%N)
curl -s -m 10 -o /dev/null "http://127.0.0.1:$port/healthz" 2>/dev/null
prc=$?
ms=$((($(date +%s%N) - t0) / 1000000))
check "plain HTTP to the TLS port fails (curl exit $prc: empty reply or reset), in ${ms} ms < 2000" \
    sh -c "[ $prc -eq 52 ] || [ $prc -eq 56 ]; [ $? -eq 0 ] && [ $ms -lt 2000 ]"
i=0
while [ $i -lt 20 ]; do   # 20 more of them, then the daemon still answers over TLS
    curl -s -m 5 -o /dev/null "http://127.0.0.1:$port/v1/vehicles" 2>/dev/null
    i=$((i + 1))
done
check "after 21 plain-HTTP attempts the daemon still answers over TLS" \
    sh -c "$tls -o /dev/null -w '%{http_code}' '$base/healthz' | grep -qx 200"
check "the plain attempts were logged as TLS errors, not requests" \
    sh -c "! grep -q 'GET /v1/vehicles' '$work/log' && grep -q 'libmicrohttpd: Error' '$work/log'"
stop
check "SIGTERM: exit 0" [ $? -eq 0 ]

# TLS and a bearer token together
head -c 24 /dev/urandom | base64 | tr '+/' '-_' | tr -d '=\n' >"$work/token"
if start --tls-cert "$work/cert.pem" --tls-key "$work/key.pem" --auth-token-file "$work/token"; then
    code=$($tls -o /dev/null -w '%{http_code}' "$base/v1/cycles")
    check "TLS + token: no token 401" [ "$code" = 401 ]
    code=$($tls -o /dev/null -w '%{http_code}' -H "Authorization: Bearer $(cat "$work/token")" \
        "$base/v1/cycles")
    check "TLS + token: correct token 200" [ "$code" = 200 ]
    stop
else
    ko "TLS + token: the daemon did not start"
fi

# HTTPS to a plain port fails cleanly too
if start; then
    curl -s -m 10 -o /dev/null --cacert "$work/cert.pem" "https://127.0.0.1:${base##*:}/healthz" 2>/dev/null
    check "HTTPS to a plain-HTTP port fails cleanly (curl exit $?)" [ $? -ne 0 ]
    code=$(curl -s -m 10 -o /dev/null -w '%{http_code}' "$base/healthz")
    check "and that daemon still answers plain HTTP" [ "$code" = 200 ]
    stop
fi

# bad key material: refused at start with a message, no listening line
refused() {   # refused NAME FLAGS...
    name=$1
    shift
    if start "$@"; then
        ko "$name (the daemon started)"
        stop
    else
        wait "$pid" 2>/dev/null
        pid=
        if [ -s "$work/log" ]; then ok "$name refused at start"; else ko "$name: no message"; fi
    fi
}
refused "a key that does not match the certificate" --tls-cert "$work/cert.pem" --tls-key "$work/other.pem"
refused "the key given as certificate" --tls-cert "$work/key.pem" --tls-key "$work/key.pem"
refused "a missing certificate file" --tls-cert "$work/nope.pem" --tls-key "$work/key.pem"
refused "--tls-cert without --tls-key" --tls-cert "$work/cert.pem"
exit 0
