#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with Clang in build-fuzz/ and runs each for a set time.
#   bash scripts/fuzz.sh [TARGET|all] [SECONDS]      (default: all, 60 s each)
# Targets: config fcd param_file net_file dataset. The committed seeds (tests/fuzz/corpus/TARGET) are
# read, never written; inputs the fuzzer finds go to build-fuzz/corpus/TARGET. A crash, leak, timeout
# or out-of-memory input is saved in build-fuzz/findings/TARGET/ and the script exits 1 after the
# remaining targets ran: minimise it (fuzz_TARGET -minimize_crash=1 FILE), fix it, and commit the
# input to tests/fuzz/regressions/TARGET/, where the normal test suite replays it.
set -euo pipefail
cd "$(dirname "$0")/.."
ALL=(config fcd param_file net_file dataset)
which="${1:-all}"
seconds="${2:-60}"
if [ "$which" = all ]; then targets=("${ALL[@]}"); else targets=("$which"); fi
for t in "${targets[@]}"; do
  [[ " ${ALL[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (one of: ${ALL[*]}, all)" >&2; exit 2; }
done
[[ "$seconds" =~ ^[0-9]+$ ]] && [ "$seconds" -gt 0 ] || { echo "fuzz.sh: SECONDS must be a whole number > 0, got '$seconds'" >&2; exit 2; }

export SUMO_HOME=/usr/share/sumo
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
[ -f build-fuzz/CMakeCache.txt ] ||
  cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DSHM_FUZZ=ON \
        -DSHM_WITH_MPI=OFF "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS=detect_leaks=1
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp"
export UBSAN_OPTIONS=print_stacktrace=1
status=0
for t in "${targets[@]}"; do
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/findings/$t"
  echo "== fuzz_$t for $seconds s"
  if ! "build-fuzz/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
         -artifact_prefix="build-fuzz/findings/$t/" "build-fuzz/corpus/$t" "tests/fuzz/corpus/$t" \
         2> "build-fuzz/findings/$t.log"; then
    status=1
    echo "fuzz_$t: finding, see build-fuzz/findings/$t.log and build-fuzz/findings/$t/" >&2
  fi
  grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "build-fuzz/findings/$t.log" | tail -2 || true
done
exit $status
