#!/usr/bin/env bash
# Builds the libFuzzer targets of the mesh readers (clang, -DCOSK_FUZZ=ON) and runs each for a
# bounded time, seeded from tests/data/good, tests/data/bad and the committed findings in
# tests/fuzz/corpus/<format>. Fails on any crash, leak, sanitizer report or timeout; a finding is
# written to ${FUZZ_DIR}/artifacts/<format>/ (add it to tests/fuzz/corpus/<format>/ once fixed).
#   FUZZ_SECONDS  seconds per format (default 20)
#   FUZZ_DIR      build folder (default build-fuzz)
#   JOBS          build jobs (default 2)
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${FUZZ_SECONDS:-20}
build=${FUZZ_DIR:-build-fuzz}
cxx=${FUZZ_CXX:-$(command -v clang++-14 || command -v clang++)}
CXX=$cxx cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOSK_FUZZ=ON \
  -DCOSK_BUILD_TESTS=OFF -DCOSK_BUILD_EXAMPLES=OFF -DCOSK_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"${JOBS:-2}" --target cosk_fuzzers
status=0
for format in off obj ply stl; do
  work="$build/fuzz-work/$format"
  artifacts="$build/artifacts/$format"
  rm -rf "$work"
  mkdir -p "$work" "$artifacts"
  # Seeds: every corpus file of this format (whatever its name says) plus the committed findings.
  for f in tests/data/good/* tests/data/bad/* tests/fuzz/corpus/"$format"/*; do
    [[ -f $f ]] || continue
    cp "$f" "$work/$(basename "$f" | tr -c 'A-Za-z0-9._\n-' _)"
  done
  echo "fuzz_read_$format: ${seconds}s from $(ls "$work" | wc -l) seeds"
  if ! ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$build/tests/fuzz/fuzz_read_$format" "$work" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$artifacts/" -print_final_stats=1 \
      >"$build/fuzz-$format.log" 2>&1; then
    echo "fuzz_read_$format: FINDING, see $build/fuzz-$format.log and $artifacts/"
    grep -m5 -E "ERROR|SUMMARY|runtime error" "$build/fuzz-$format.log" || true
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/fuzz-$format.log" | tr '\n' ' '
    echo
  fi
done
exit $status
