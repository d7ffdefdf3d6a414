#!/usr/bin/env bash
# Three `knowteam plan team` processes, each one engine, form a team over ipc:// sockets and
# split the tasks of examples/plans/team (Fetch and Guard exactly once, Patrol for the rest).
# Each process runs for a fixed time (--seconds); the check is on what they report at the end.
set -euo pipefail
knowteam=$1
plans=$2
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

addr() { echo "ipc://$work/agent$1"; }
for i in 1 2 3; do
  peers=()
  for j in 1 2 3; do [[ $j != "$i" ]] && peers+=(--peer "$(addr "$j")"); done
  "$knowteam" plan team "$plans" --master Team --agent-id "$i" --bind "$(addr "$i")" \
    "${peers[@]}" --seconds 4 --json > "$work/agent$i.log" 2>&1 &
  pids+=($!)
done
status=0
for p in "${pids[@]}"; do wait "$p" || status=$?; done
pids=()
for i in 1 2 3; do
  echo "--- agent $i: $(grep -c '"rule"' "$work/agent$i.log" || true) rule applications"
  tail -1 "$work/agent$i.log"
done
[[ $status == 0 ]] || { echo "FAIL: a process exited with $status"; exit 1; }
tasks=$(for i in 1 2 3; do tail -1 "$work/agent$i.log" | grep -o '"Duties":"[A-Za-z]*"'; done | sort | tr '\n' ' ')
[[ "$tasks" == '"Duties":"Fetch" "Duties":"Guard" "Duties":"Patrol" ' ]] \
  || { echo "FAIL: tasks are '$tasks'"; exit 1; }
for i in 1 2 3; do
  tail -1 "$work/agent$i.log" | grep -q '"team":\[1,2,3\]' || { echo "FAIL: agent $i does not see all three"; exit 1; }
done
echo "PASS: three processes, one team: $tasks"
