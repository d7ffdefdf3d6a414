#!/usr/bin/env bash
# Builds (if needed) and runs one libFuzzer target of the clang fuzz preset for a bounded number of
# inputs and seconds, with a fixed seed, starting from its seed corpus. Used by the CTest tests
# fuzz.<name>; also handy by hand:  scripts/run-fuzzer.sh <name> <corpus-dir> [runs] [seconds]
set -euo pipefail
name=$1 corpus=$2 runs=${3:-100000} seconds=${4:-60}
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build/fuzz"

if [[ ! -f "$build/build.ninja" ]]; then
  (cd "$root" && cmake --preset fuzz >/dev/null)
fi
cmake --build "$build" --target "$name" -j "$(nproc)" >/dev/null

work="$build/corpus/$name"      # new inputs land here, never in the source tree
artifacts="$build/artifacts/$name/"
mkdir -p "$work" "$artifacts"
[[ -d "$corpus" ]] || { echo "run-fuzzer: no seed corpus at $corpus" >&2; exit 1; }

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
exec "$build/bin/$name" -seed=1 -runs="$runs" -max_total_time="$seconds" -max_len=65536 \
  -artifact_prefix="$artifacts" -print_final_stats=1 "$work" "$corpus"
