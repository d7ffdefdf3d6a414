#!/usr/bin/env bash
# make demo: the longest real end-to-end paths KnowTeam has so far, on embedded defaults.
#  1. an ASP program through the knowledge base;
#  2. an ALICA plan executed by the engine (one agent, simulated time);
#  3. a robot agent taught by a human over the middleware: a rule, a query, a command.
set -euo pipefail
knowteam=${1:-build/bin/knowteam}
root="$(cd "$(dirname "$0")/.." && pwd)"
work=$(mktemp -d)
agent_pid=
cleanup() {
  [[ -n "$agent_pid" ]] && kill "$agent_pid" 2>/dev/null && wait "$agent_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
step() { printf '\n== %s\n' "$*"; }

step "1. Three-colouring a graph with the knowledge base (examples/asp/colouring.lp)"
"$knowteam" kb solve "$root/examples/asp/colouring.lp" --models 0

step "2. The ALICA engine runs examples/plans/coffee (one agent, simulated time)"
"$knowteam" plan run "$root/examples/plans/coffee" --master Coffee --steps 40

step "3. Alice teaches the robot leonardo over the middleware (knowteam agent + knowteam teach)"
for who in alice leonardo; do "$knowteam" identity make "$who" --dir "$work" >/dev/null; done
printf 'cup(c1). cup(c2).\n' > "$work/cups.lp"
cat > "$work/leonardo.json" <<JSON
{ "identity": "leonardo.id", "inbox": "ipc://$work/inbox", "outbox": "ipc://$work/outbox",
  "journal": "leonardo.journal", "programs": ["cups.lp"],
  "peers": [ { "identity": "alice.pub", "role": "human" } ], "teachers": ["alice"] }
JSON
"$knowteam" agent --config "$work/leonardo.json" > "$work/agent.log" 2>&1 &
agent_pid=$!
teach() {
  echo "alice> $*"
  "$knowteam" teach --identity "$work/alice.id" --to "$work/leonardo.pub" \
    --inbox "ipc://$work/inbox" --outbox "ipc://$work/outbox" --timeout 20 "$@" || true
}
teach inform 'graspable(X) :- cup(X).'
teach query 'graspable(wildcard)'
teach inform 'broken(X :- cup(X).'
teach command bring colour=red to=office
for _ in $(seq 1 50); do grep -q '^task 1 ' "$work/agent.log" && break; sleep 0.1; done
kill -TERM "$agent_pid"; wait "$agent_pid" || true; agent_pid=
echo "--- what leonardo printed"
grep -v -E '^\S+ \S+ (debug|trace)' "$work/agent.log"
