#!/usr/bin/env bash
# `make test` and `make test-slow`: run make targets as timed phases, some side by side, and
# print each phase's time and the total at the end.
#   tools/phases.sh "a b" "c" ...   each argument is a group run in order; the targets of a
#                                   group run side by side, each with its output kept in a log
#                                   and printed whole when it ends (so logs do not interleave).
# A failed phase fails the run once its group has finished; the table still prints.
set -uo pipefail
cd "$(dirname "$0")/.."
logs=target/phases
mkdir -p "$logs"
declare -a rows=()
failed=()
t_all=$(date +%s)

run_group() {
  local -a targets=($1) pids=()
  local t
  for t in "${targets[@]}"; do
    if [ ${#targets[@]} -eq 1 ]; then
      ( s=$(date +%s); make --no-print-directory "$t"; rc=$?; echo "$rc $(( $(date +%s) - s ))" >"$logs/$t.rc"; exit $rc ) &
    else
      ( s=$(date +%s); make --no-print-directory "$t" >"$logs/$t.log" 2>&1; rc=$?; echo "$rc $(( $(date +%s) - s ))" >"$logs/$t.rc"; exit $rc ) &
    fi
    pids+=($!)
  done
  local i
  for i in "${!targets[@]}"; do
    wait "${pids[$i]}"
    t=${targets[$i]}
    if [ ${#targets[@]} -gt 1 ]; then
      echo "=== $t (ran beside: ${targets[*]})"
      cat "$logs/$t.log"
    fi
    read -r rc secs <"$logs/$t.rc"
    rows+=("$(printf '%-16s %4d s  %s' "$t" "$secs" "$([ "$rc" = 0 ] && echo ok || echo FAILED)")")
    [ "$rc" = 0 ] || failed+=("$t")
  done
}

for group in "$@"; do
  run_group "$group"
  [ ${#failed[@]} -eq 0 ] || break
done
total=$(( $(date +%s) - t_all ))
echo
echo "phases (side by side where a group names several):"
printf '  %s\n' "${rows[@]}"
printf '  %-16s %4d s  (%dm %02ds)\n' total "$total" $((total / 60)) $((total % 60))
if [ ${#failed[@]} -gt 0 ]; then
  echo "FAILED: ${failed[*]}"
  exit 1
fi
