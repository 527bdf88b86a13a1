#!/usr/bin/env bash
# Prints the figures of every fuzz target that ran clean (run_fuzzer.sh's <work_dir>/result)
# and a closing line; fails when no target ran clean.
#   fuzz_summary.sh <work_root> <target_count>
set -uo pipefail

root=$1 expected=$2
shopt -s nullglob
results=("$root"/*/result)
total_runs=0
for r in "${results[@]}"; do
  read -r name _ runs _ exec_s _ cov _ ft _ corp < "$r"
  printf 'fuzz %-18s runs %9s  exec/s %6s  cov %5s  ft %6s  corpus %5s\n' \
    "$name" "$runs" "$exec_s" "$cov" "$ft" "$corp"
  total_runs=$((total_runs + runs))
done
if ((${#results[@]} == 0)); then
  echo "fuzz summary: FAIL: no target ran clean (results under $root)"
  exit 1
fi
echo "fuzz summary: ${#results[@]} of $expected targets ran clean, $total_runs inputs in all"
