#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (fuzz/CMakeLists.txt) and runs each for a bounded time.
#   fuzz/run.sh BUILD_DIR SECONDS          each target SECONDS seconds; the corpus grows in
#                                          BUILD_DIR/corpus/NAME (make fuzz)
#   fuzz/run.sh --smoke BUILD_DIR SECONDS  each target at most SECONDS seconds and 20000 runs on
#                                          a scratch corpus (make test)
# Without clang++ and its libFuzzer runtime the fuzzing is skipped (exit 0) with a note. A
# crash, sanitizer report or leak fails (exit 1) and leaves the input in BUILD_DIR/crashes/.
set -euo pipefail

smoke=0
if [ "${1:-}" = "--smoke" ]; then smoke=1; shift; fi
build=${1:-build-fuzz}
seconds=${2:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
cxx=${FUZZ_CXX:-clang++}

if ! command -v "$cxx" >/dev/null 2>&1; then
  echo "fuzz: $cxx not found, fuzzing skipped (install clang and libclang-rt-dev)" >&2
  exit 0
fi
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
printf 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n' \
  >"$probe/p.cc"
if ! "$cxx" -fsanitize=fuzzer,address,undefined "$probe/p.cc" -o "$probe/p" >/dev/null 2>&1; then
  echo "fuzz: $cxx cannot build libFuzzer targets (libclang-rt-dev missing?), fuzzing skipped" >&2
  exit 0
fi

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root/fuzz" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    >/dev/null
fi
cmake --build "$build" -j "${JOBS:-2}" >/dev/null

mkdir -p "$build/crashes"
status=0
for name in conf trace protocol replay; do
  case $name in
    conf) seeds=$root/tests/data/conf ;;
    trace) seeds=$root/tests/data/traces ;;
    protocol) seeds=$root/fuzz/corpus/protocol ;;
    replay) seeds=$root/tests/data/rcg ;;
  esac
  if [ $smoke = 1 ]; then
    corpus=$probe/$name
    limits=(-runs=20000 -max_total_time="$seconds")
  else
    corpus=$build/corpus/$name
    limits=(-max_total_time="$seconds")
  fi
  mkdir -p "$corpus"
  log=$build/$name.log
  if "$build/${name}_fuzz" "${limits[@]}" -print_final_stats=1 -artifact_prefix="$build/crashes/$name-" \
    "$corpus" "$seeds" >"$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "fuzz: $name: ${runs:-?} runs, no failure"
  else
    echo "fuzz: $name: FAILED (log $log, input in $build/crashes/):" >&2
    grep -E 'ERROR|runtime error|SUMMARY|Test unit written' "$log" | head -5 >&2
    status=1
  fi
done
exit $status
