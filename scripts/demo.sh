#!/usr/bin/env bash
# make demo: the service-robot scenario (thesis §12.2) on embedded defaults, then the shorter
# end-to-end paths underneath it:
#  0. three robots serve transport tasks on the department map, headless, in the four knowledge
#     configurations, and the summary table beside the thesis's figures;
#  1. an ASP program through the knowledge base;
#  2. an ALICA plan executed by the engine (one agent, simulated time);
#  3. a robot agent taught by a human over the middleware: a rule, a query, a command;
#  4. a team of one's own on the agent runtime: the tidy-up team (examples/teams/tidyup), three
#     agents as processes under `knowteam launch`, taught by a human, for a short while.
set -euo pipefail
knowteam=${1:-build/bin/knowteam}
root="$(cd "$(dirname "$0")/.." && pwd)"
work=$(mktemp -d)
agent_pid=
launch_pid=
cleanup() {
  [[ -n "$agent_pid" ]] && kill "$agent_pid" 2>/dev/null && wait "$agent_pid" 2>/dev/null
  [[ -n "$launch_pid" ]] && kill -INT "$launch_pid" 2>/dev/null && wait "$launch_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
step() { printf '\n== %s\n' "$*"; }

step "0. Service robots: 3 robots, 8 cups, the department map; 250 tasks per knowledge configuration"
cd "$root"  # the map and the ConceptNet edges are read from ../shared
mkdir -p "$work/srsim"
"$knowteam" srsim experiment --tasks 250 --seed 1 --quiet --csv "$work/srsim/tasks.csv" \
  --svg "$work/srsim/fig12_8.svg"
cat <<TEXT
(simulated time, faster than real time; the full experiment: knowteam srsim experiment --tasks 3000)
To watch the simulator live in the Studio (map, robots, cups, doors; start and stop):
  $knowteam studio --srsim-map ../shared/maps/department/Department.tmx --srsim-run
then open the address it prints; docs/USER_GUIDE.md "Service robots" has the rest.
TEXT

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

step "4. The tidy-up team: three agents of the runtime under knowteam launch (examples/teams/tidyup)"
# The example as shipped, with the plugin this build made (build/lib/libtidyup.so).
cp -r "$root/examples/teams/tidyup" "$work/tidyup"
plugin="$(dirname "$knowteam")/../lib/libtidyup.so"
sed -i "s|plugin/build/libtidyup.so|$(cd "$(dirname "$plugin")" && pwd)/libtidyup.so|" "$work"/tidyup/*.yaml
"$knowteam" launch "$work/tidyup/team.yaml" --color never > "$work/team.log" 2>&1 &
launch_pid=$!
for _ in $(seq 1 200); do [[ $(grep -c 'plans Tidy' "$work/team.log") -ge 3 ]] && break; sleep 0.1; done
tidy() {  # alice tells robot $1 what she knows
  echo "alice> $1: inform '$2'"
  "$knowteam" teach --identity "$work/tidyup/keys/alice.id" --to "$work/tidyup/keys/$1.pub" \
    --inbox "tcp://127.0.0.1:$3" --outbox "tcp://127.0.0.1:$4" --timeout 20 inform "$2" || true
}
fact='at(cup1, bedroom). belongs(cup1, kitchen).'
tidy alpha "$fact" 7201 7301
tidy beta "$fact" 7202 7302
tidy gamma "$fact" 7203 7303
for _ in $(seq 1 300); do grep -q 'delivered cup1' "$work/team.log" && break; sleep 0.1; done
kill -INT "$launch_pid"; wait "$launch_pid" || true; launch_pid=
echo "--- what the team printed (the robots' patrols left out)"
grep -v -E 'patrols the|debug|trace' "$work/team.log" | head -60
grep -q 'delivered cup1' "$work/team.log" || { echo "the team did not tidy up cup1"; exit 1; }
