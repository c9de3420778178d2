#!/usr/bin/env bash
# Runs every libFuzzer harness of tests/fuzz for a bounded time under ASan + UBSan.
#   tests/fuzz/run_all.sh BUILD_DIR [SECONDS_PER_HARNESS] [HARNESS...]
# BUILD_DIR holds a -DBLADESAIL_FUZZ=ON build (its fuzz/ folder); SECONDS
# defaults to 60 (CI); FUZZ_JOBS harnesses run at once (default: nproc).
# Each harness's corpus lives in BUILD_DIR/fuzz-corpus/<name> (seeded from the
# bundled data, kept between runs), crashing inputs go to
# BUILD_DIR/fuzz-artifacts/<name>/ and the log to BUILD_DIR/fuzz-logs/<name>.log.
# Exit 0 when no harness found anything; 1 otherwise (the logs say what).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "${1:?usage: run_all.sh BUILD_DIR [SECONDS] [HARNESS...]}" && pwd)"
seconds="${2:-60}"
shift $(($# < 2 ? $# : 2))
jobs="${FUZZ_JOBS:-$(nproc)}"

# Seeds of each harness: bundled data of its kind, plus tests/fuzz/seeds.
seeds() {
  local s="$root/tests/fuzz/seeds"
  case "$1" in
    fuzz_csv_table) echo "$root"/data/{airfoils,profiles,verification}/*.csv "$s"/*.csv ;;
    fuzz_airfoil_csv) echo "$root"/data/airfoils/*.csv "$root"/data/verification/aero_naca0012_m03.csv ;;
    fuzz_profile_csv) echo "$root"/data/profiles/*.csv ;;
    fuzz_spectrum_csv) echo "$s"/spectrum.csv ;;
    fuzz_airwake_csv) echo "$s"/airwake_*.csv ;;
    fuzz_airwake_tecplot) echo "$s"/airwake_*.dat ;;
    fuzz_json_rotor) echo "$root"/data/rotors/*.json "$root"/data/verification/uniform_*.json ;;
    fuzz_json_airfoil) echo "$root"/data/airfoils/*.json ;;
    fuzz_json_case | fuzz_json_shol | fuzz_json_section)
      grep -l "\"kind\": *\"${1#fuzz_json_}\"" "$root"/studies/examples/*.json ;;
    fuzz_json_study) echo "$s"/study.json ;;
    fuzz_json_regression) echo "$root"/studies/regression/*.json ;;
    fuzz_quoting) echo "$s"/quoting.txt ;;
    *) echo "run_all.sh: no seeds for $1" >&2; return 1 ;;
  esac
}

if [ $# -gt 0 ]; then
  harnesses=("$@")
else
  harnesses=()
  for exe in "$build"/fuzz/fuzz_*; do harnesses+=("$(basename "$exe")"); done
fi
[ ${#harnesses[@]} -gt 0 ] || { echo "run_all.sh: no harnesses in $build/fuzz" >&2; exit 1; }

# Dictionary of each harness (tokens libFuzzer splices into its mutations).
dict_of() {
  case "$1" in
    fuzz_json_*) echo "$root/tests/fuzz/dicts/json.dict" ;;
    fuzz_airwake_tecplot) echo "$root/tests/fuzz/dicts/tecplot.dict" ;;
    *) echo "$root/tests/fuzz/dicts/csv.dict" ;;
  esac
}

run_one() {
  local name="$1" corpus="$build/fuzz-corpus/$1" artifacts="$build/fuzz-artifacts/$1/"
  mkdir -p "$corpus" "$artifacts" "$build/fuzz-logs"
  # shellcheck disable=SC2046
  cp -n $(seeds "$name") "$corpus"/ 2>/dev/null || true
  # -timeout: one input taking longer is a hang; -rss_limit_mb/-malloc_limit_mb: an
  # unbounded allocation is a finding too.
  if ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 UBSAN_OPTIONS=print_stacktrace=1 \
     "$build/fuzz/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -malloc_limit_mb=1024 -print_final_stats=1 -dict="$(dict_of "$name")" \
       -artifact_prefix="$artifacts" "$corpus" \
       >"$build/fuzz-logs/$name.log" 2>&1; then
    local runs
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/fuzz-logs/$name.log")
    echo "fuzz: $name: ok, ${runs:-?} executions in ${seconds} s, corpus $(ls "$corpus" | wc -l) inputs"
  else
    echo "fuzz: $name: FOUND A PROBLEM (log: $build/fuzz-logs/$name.log, input in $artifacts)"
    grep -m 5 -E "ERROR|SUMMARY|runtime error|uncaught|Test unit written" \
      "$build/fuzz-logs/$name.log" || true
    return 1
  fi
}

status=0
running=0
for h in "${harnesses[@]}"; do
  run_one "$h" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || status=1
    running=$((running - 1))
  fi
done
while [ "$running" -gt 0 ]; do
  wait -n || status=1
  running=$((running - 1))
done
exit $status
