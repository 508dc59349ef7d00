#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/) with clang, AddressSanitizer and
# UBSan into build-fuzz/, then runs each one in turn, or the one named, for a
# set time, and prints per target its executions, executions per second and
# the crashes found (with where their inputs went).
#   tools/fuzz.sh [TARGET] [SECONDS]     TARGET: midi audio dancer population (all by default)
#   tools/fuzz.sh 600                     every target for 10 minutes, one after another
#   tools/fuzz.sh midi 600                the MIDI reader only
# The fuzzers run one at a time, one job each (-jobs=1), under nice. New inputs
# go to build-fuzz/corpus/TARGET (the seeds in tests/fuzz/corpus/TARGET stay
# as they are), crash inputs to build-fuzz/crashes/TARGET, logs to
# build-fuzz/logs/TARGET. Exit code 1 when any target found a crash.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DANCEVO_FUZZ_BUILD_DIR:-$root/build-fuzz}
all_targets=(midi audio dancer population)

targets=("${all_targets[@]}")
seconds=60
for argument in "$@"; do
  if [[ $argument =~ ^[0-9]+$ ]]; then
    seconds=$argument
  elif [[ " ${all_targets[*]} " == *" $argument "* ]]; then
    targets=("$argument")
  else
    echo "usage: tools/fuzz.sh [${all_targets[*]// /|}] [SECONDS]" >&2
    exit 2
  fi
done

# Debian's clang carries libFuzzer; install it when it is missing.
if ! command -v clang++ > /dev/null; then
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo=sudo
  apt-cache show clang > /dev/null 2>&1 || $sudo apt-get update
  $sudo apt-get install -y clang
fi

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DDANCEVO_WERROR=ON \
  -DDANCEVO_FUZZ=ON -DDANCEVO_SANITIZE=ON -DDANCEVO_PYTHON=OFF -DDANCEVO_TESTS=OFF \
  -DDANCEVO_BENCHMARKS=OFF > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
nice cmake --build "$build" --parallel 2 --target "${all_targets[@]/#/fuzz_}"

# Inputs bigger than the biggest seed add nothing for these readers but time.
declare -A max_len=([midi]=65536 [audio]=65536 [dancer]=131072 [population]=131072)

export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Leaks inside the system libraries we decode with (see the file); ours are not suppressed.
export LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0

stat_of() {  # stat_of LOG NAME: a number from libFuzzer's -print_final_stats lines
  grep -ao "stat::$2: *[0-9]*" "$1" | tail -1 | grep -o '[0-9]*$' || echo "?"
}

summary=()
found_any=0
for target in "${targets[@]}"; do
  corpus=$build/corpus/$target crashes=$build/crashes/$target logs=$build/logs/$target
  mkdir -p "$corpus" "$crashes" "$logs"
  before=$(find "$crashes" -type f | wc -l)
  options=(-max_total_time="$seconds" -jobs=1 -timeout=10 -rss_limit_mb=2048
    -max_len="${max_len[$target]}" -print_final_stats=1 -artifact_prefix="$crashes/")
  [[ -f $root/tests/fuzz/$target.dict ]] && options+=(-dict="$root/tests/fuzz/$target.dict")
  echo "== fuzz_$target for $seconds s (log: $logs/fuzz-0.log)"
  started=$(date +%s)
  # With -jobs, libFuzzer runs a worker that logs to fuzz-0.log in the folder it starts in.
  (cd "$logs" && nice "$build/tests/fuzz/fuzz_$target" "${options[@]}" \
    "$corpus" "$root/tests/fuzz/corpus/$target") > "$logs/driver.log" 2>&1 || true
  elapsed=$(($(date +%s) - started))
  log=$logs/fuzz-0.log
  runs=$(stat_of "$log" number_of_executed_units)
  speed=$(stat_of "$log" average_exec_per_sec)
  rss=$(stat_of "$log" peak_rss_mb)
  # The last status line: "#RUNS DONE cov: EDGES ft: FEATURES corp: UNITS/SIZE ...".
  coverage=$({ grep -a 'DONE ' "$log" || true; } | tail -1 |
    sed -n 's/.* cov: \([0-9]*\).* corp: \([0-9]*\).*/\1 edges, \2 inputs/p')
  new=$(find "$crashes" -type f | wc -l)
  found=$((new - before))
  ((found == 0)) || found_any=1
  line=$(printf '%-11s %6s s  %10s runs  %6s exec/s  %5s MB  %-24s %d crash(es)' \
    "$target" "$elapsed" "$runs" "$speed" "$rss" "${coverage:-?}" "$found")
  ((found == 0)) || line+="  -> $crashes/"
  summary+=("$line")
  echo "$line"
done

echo
echo "target        time     executions        speed       peak   coverage, corpus         crashes"
printf '%s\n' "${summary[@]}"
exit $found_any
