#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time and fails on any finding (docs/fuzzing.md).
#   run_fuzzer.sh <fuzzer> <seed_dir> <work_dir> <seconds> [input_timeout_s]
# The target starts from its seed corpus (never written to) plus the inputs earlier runs found
# (<work_dir>/corpus); crashes, leaks, sanitizer reports, timeouts and out-of-memory inputs are
# findings: libFuzzer exits non-zero and saves the input as <work_dir>/artifacts/<kind>-<sha1>.
# A run that executes no input fails too. Prints one line: runs, exec/s, cov, ft, corpus size;
# writes the same figures to <work_dir>/result for fuzz_summary.sh.
set -uo pipefail

fuzzer=$1 seeds=$2 work=$3 seconds=$4 input_timeout=${5:-10}
name=$(basename "$fuzzer" _fuzzer)
mkdir -p "$work/corpus" "$work/artifacts"
rm -f "$work/result"
log=$work/fuzz.log

if [[ ! -d "$seeds" ]] || [[ -z "$(ls -A "$seeds")" ]]; then
  echo "fuzz $name: FAIL: no seed corpus in $seeds"
  exit 1
fi

# -rss_limit_mb: a parser that needs more than 2 GB for one input is a finding (out-of-memory).
"$fuzzer" -max_total_time="$seconds" -timeout="$input_timeout" -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$work/artifacts/" "$work/corpus" "$seeds" > "$log" 2>&1
status=$?

# libFuzzer's last status line: "#N DONE cov: C ft: F corp: K/S exec/s: E rss: R".
last=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
runs=$(grep -oE 'stat::number_of_executed_units: +[0-9]+' "$log" | grep -oE '[0-9]+$')
exec_s=$(grep -oE 'stat::average_exec_per_sec: +[0-9]+' "$log" | grep -oE '[0-9]+$')
cov=$(grep -oE 'cov: [0-9]+' <<< "$last" | grep -oE '[0-9]+$')
ft=$(grep -oE 'ft: [0-9]+' <<< "$last" | grep -oE '[0-9]+$')
corp=$(grep -oE 'corp: [0-9]+' <<< "$last" | grep -oE '[0-9]+$')
figures="runs ${runs:-0} exec/s ${exec_s:-0} cov ${cov:-0} ft ${ft:-0} corpus ${corp:-0}"

if ((status != 0)); then
  echo "fuzz $name: FAIL (libFuzzer exit $status): $figures; artifacts in $work/artifacts"
  grep -E 'ERROR: |SUMMARY: |runtime error|Test unit written|==ERROR' "$log" | head -n 20
  echo "--- last lines of $log"
  tail -n 60 "$log"
  exit 1
fi
if [[ -z "$runs" ]] || ((runs == 0)); then
  echo "fuzz $name: FAIL: no input was executed ($log)"
  tail -n 20 "$log"
  exit 1
fi
echo "$name $figures" > "$work/result"
echo "fuzz $name: ok, ${seconds} s: $figures"
