#!/bin/sh
# fuzz/jansson.sh OUT - Debian's jansson built from its source package under the fuzzers'
# instrumentation (clang -fsanitize=fuzzer-no-link,address,undefined), installed static in
# OUT/jansson (include/, lib/libjansson.a). Without it libFuzzer sees no edge inside the
# parser and is nearly blind (docs/reliability.md). Needs dpkg-dev (apt-get source), cmake and a
# deb-src line: as root, one is added for the mirror apt already uses if none exists.
set -eu
out=${1:-build-fuzz}
mkdir -p "$out"
out=$(cd "$out" && pwd)
[ -f "$out/jansson/lib/libjansson.a" ] && exit 0
if ! grep -rqs '^Types:.*deb-src\|^deb-src ' /etc/apt/sources.list /etc/apt/sources.list.d/; then
    if [ "$(id -u)" != 0 ]; then
        echo "fuzz/jansson.sh: no deb-src line in /etc/apt; add one (as root) and rerun" >&2
        exit 1
    fi
    # the mirror and suites of the first deb source apt uses
    src=$(grep -rlhs '^Types: *deb$' /etc/apt/sources.list.d/*.sources | head -n 1)
    if [ -n "$src" ]; then
        sed -n '1,/^$/p' "$src" | sed 's/^Types: *deb$/Types: deb-src/' \
            >/etc/apt/sources.list.d/hhosim-deb-src.sources
    else
        grep -h '^deb ' /etc/apt/sources.list | head -n 1 | sed 's/^deb /deb-src /' \
            >/etc/apt/sources.list.d/hhosim-deb-src.list
    fi
    apt-get update -qq
fi
rm -rf "$out/jansson-src"
mkdir -p "$out/jansson-src"
(cd "$out/jansson-src" && apt-get source -qq jansson >/dev/null 2>&1 ||
    apt-get source jansson)
dir=$(find "$out/jansson-src" -mindepth 1 -maxdepth 1 -type d -name 'jansson-*' | head -n 1)
cd "$dir"
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined"
# the upstream CMake build (Debian's rules run autoreconf; the sources are the same)
cmake -S . -B "$out/jansson-build" -DCMAKE_C_COMPILER=clang -DCMAKE_C_FLAGS="$flags" \
    -DCMAKE_BUILD_TYPE=None -DCMAKE_INSTALL_PREFIX="$out/jansson" -DJANSSON_BUILD_DOCS=OFF \
    -DJANSSON_EXAMPLES=OFF -DJANSSON_WITHOUT_TESTS=ON -DJANSSON_BUILD_SHARED_LIBS=OFF >/dev/null
cmake --build "$out/jansson-build" -j 2 >/dev/null
cmake --install "$out/jansson-build" >/dev/null
echo "instrumented jansson: $out/jansson/lib/libjansson.a ($(basename "$dir"))"
