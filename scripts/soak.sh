#!/usr/bin/env bash
# Soak: run the README's test command (`cargo build && cargo test`) several times while a
# CPU-heavy job competes for the machine, and report pass or fail per run. A test that
# fails only under load is a flaky test.
#
#   scripts/soak.sh                      # 5 runs of the full command, load on every core
#   SOAK_RUNS=1 SOAK_TEST_ARGS="--release --test glx" scripts/soak.sh   # one short run
#
# SOAK_RUNS      runs (default 5)
# SOAK_TEST_ARGS arguments to `cargo test` and `cargo build` (default none: the README's
#                command); e.g. "--release --test glx" for a subset
# SOAK_LOAD      busy processes beside the tests (default: the number of cores)
# Logs go to target/soak/run-N.log; the exit status is 0 only when every run passed.
set -uo pipefail
cd "$(dirname "$0")/.."

runs=${SOAK_RUNS:-5}
args=${SOAK_TEST_ARGS:-}
load=${SOAK_LOAD:-$(nproc)}
logs=target/soak
mkdir -p "$logs"

# The competing job: busy loops, one per core, ended by their own pids on exit.
pids=()
stop_load() {
    for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
    for p in "${pids[@]}"; do wait "$p" 2>/dev/null; done
    pids=()
}
trap stop_load EXIT
for _ in $(seq "$load"); do
    ( while :; do :; done ) &
    pids+=($!)
done
echo "soak: $runs run(s) of 'cargo build $args && cargo test $args' beside $load busy process(es)"

passed=0
for i in $(seq "$runs"); do
    log="$logs/run-$i.log"
    start=$(date +%s)
    # shellcheck disable=SC2086 # the arguments are meant to split
    if cargo build $args >"$log" 2>&1 && cargo test $args >>"$log" 2>&1; then
        result=PASS
        passed=$((passed + 1))
    else
        result=FAIL
    fi
    secs=$(($(date +%s) - start))
    summary=$(grep -E '^test result:' "$log" | awk '{p += $4; f += $6} END {printf "%d passed, %d failed", p, f}')
    echo "run $i: $result in ${secs} s ($summary; log $log)"
    if [ "$result" = FAIL ]; then
        grep -E '^test .* FAILED$|^---- ' "$log" | sed 's/^/    /' | head -20
    fi
done
stop_load
echo "soak: $passed of $runs runs passed"
[ "$passed" -eq "$runs" ]
