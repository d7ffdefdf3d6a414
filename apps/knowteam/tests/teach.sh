#!/usr/bin/env bash
# knowteam agent + knowteam teach as separate processes over ipc:// sockets: teach a rule, query
# it, have a syntax error refused, restart the agent and find the rule still taught, send a
# command, and see a stranger go unanswered; the knowledge-base console: a teacher's commands and
# undo, a peer who is no teacher and a stranger refused. Every wait is bounded by --timeout.
set -euo pipefail
knowteam=$1
work=$(mktemp -d)
agent_pid=
cleanup() {
  [[ -n "$agent_pid" ]] && kill "$agent_pid" 2>/dev/null && wait "$agent_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

fail() { echo "FAIL: $*"; echo "--- agent log"; cat "$work/agent.log" || true; exit 1; }
expect() {  # expect <exit code> <regex> <command...>
  local want=$1 pattern=$2; shift 2
  local out code=0
  out=$("$@" 2>&1) || code=$?
  echo "$ ${*:2}"; echo "$out"
  [[ $code == "$want" ]] || fail "exit code $code, expected $want"
  grep -Eq "$pattern" <<<"$out" || fail "output does not match '$pattern'"
}

for who in alice bob leonardo mallory; do
  "$knowteam" identity make "$who" --dir "$work" >/dev/null
done
cat > "$work/cups.lp" <<'LP'
cup(c1). cup(c2).
LP
cat > "$work/agent.json" <<JSON
{
  "identity": "leonardo.id",
  "inbox": "ipc://$work/inbox",
  "outbox": "ipc://$work/outbox",
  "journal": "leonardo.journal",
  "programs": ["cups.lp"],
  "peers": [ { "identity": "alice.pub", "role": "human" }, { "identity": "bob.pub", "role": "human" } ],
  "teachers": ["alice"],
  "sharedPredicates": ["at/2"]
}
JSON

start_agent() {
  "$knowteam" agent --config "$work/agent.json" >>"$work/agent.log" 2>&1 &
  agent_pid=$!
}
teach() {
  "$knowteam" teach --identity "$work/$1.id" --to "$work/leonardo.pub" \
    --inbox "ipc://$work/inbox" --outbox "ipc://$work/outbox" --timeout "${TIMEOUT:-20}" "${@:2}"
}

start_agent
expect 0 '^accepted: taught' teach alice inform 'graspable(X) :- cup(X).'
expect 0 'in all models: graspable\(c1\) graspable\(c2\)' teach alice query 'graspable(wildcard)'
expect 1 'refused: .*syntax error' teach alice inform 'broken(X :- cup(X).'
# The guide's example: what is taught means the same in any order.
expect 0 '^accepted: taught' teach alice inform 'cup(c3).'
expect 0 'in all models: graspable\(c1\) graspable\(c2\) graspable\(c3\)' teach alice query 'graspable(wildcard)'
expect 0 '^accepted: taught' teach alice inform ':- broken(m1).'
expect 1 'refused: .*inconsistent' teach alice inform 'broken(m1).'
# The agent by id and key instead of its .pub file.
shown=$("$knowteam" identity show "$work/leonardo.pub")
id=$(awk '/^id /{print $2}' <<<"$shown"); key=$(awk '/^public key /{print $3}' <<<"$shown")
expect 0 'in all models: cup\(c1\)' "$knowteam" teach --identity "$work/alice.id" --agent-id "$id" \
  --agent-key "$key" --inbox "ipc://$work/inbox" --outbox "ipc://$work/outbox" query 'cup(c1)'
expect 2 'agent-key' "$knowteam" teach --identity "$work/alice.id" --agent-id "$id" \
  --inbox "ipc://$work/inbox" --outbox "ipc://$work/outbox" query 'cup(c1)'
expect 0 'in all models: graspable\(c1\) graspable\(c2\)' teach alice query 'graspable(wildcard)'

kill -TERM "$agent_pid"; wait "$agent_pid" || true; agent_pid=
grep -q "stopped" "$work/agent.log" || fail "the agent did not stop cleanly"
start_agent
expect 0 'in all models: graspable\(c1\) graspable\(c2\)' teach alice query 'graspable(wildcard)'
expect 0 '^accepted: queued as task 1' teach alice command bring colour=red to=office
# The agent prints the task when its operator takes it; wait for that line (bounded).
for _ in $(seq 1 100); do grep -q "task 1 from alice: bring colour=red to=office" "$work/agent.log" && break; sleep 0.1; done
grep -q "task 1 from alice: bring colour=red to=office" "$work/agent.log" || fail "the command did not reach the task queue"

# Script mode: one action a line on standard input.
out=$(printf 'query cup(c1)\ninform graspable2(X) :- graspable(X).\nquery graspable2(c2)\n' | teach alice)
echo "$out"
grep -q "^accepted: taught" <<<"$out" || fail "script mode did not teach"
grep -q "in all models: graspable2(c2)" <<<"$out" || fail "script mode did not query"

# Unknown to the agent: dropped unread, so no reply.
TIMEOUT=1 expect 1 'no reply from leonardo' teach mallory inform 'owner(c1, mallory).'
grep -q "unknown key" "$work/agent.log" || fail "the agent did not log the unknown key"
# The knowledge-base console (what `knowteam studio --kb-connect` sends): the teacher's commands
# in the `knowteam kb` language, and undo, which takes back the ground and then the rules.
expect 0 'graspable\(c1\)' teach alice console solve
expect 0 '^console: ok' teach alice console 'add mine reachable(X) :- cup(X).'
expect 0 '^console: ok' teach alice console 'ground mine'
expect 0 'reachable\(c1\)' teach alice console solve
expect 0 'undone: ground mine' teach alice undo
out=$(teach alice console models); echo "$out"
grep -q 'cup(c1)' <<<"$out" || fail "the models are gone after undo"
grep -q 'reachable' <<<"$out" && fail "undo left the rule in force"
expect 0 'undone: add mine' teach alice undo
expect 1 "console: 'load' names files" teach alice console 'load base /etc/hostname'
expect 1 'refused: bob is not a teacher of leonardo' teach bob console solve
TIMEOUT=5 expect 1 'refused: your key .* is not known to leonardo' teach mallory console solve
# A request over the agent's budget is refused with the reason, and the agent goes on answering.
expect 1 '^refused: grounding it produces more than 200000 rules and atoms' teach alice inform 'big(X,Y) :- X=1..1500, Y=1..1500.'
expect 0 'in all models: cup\(c1\)' teach alice query 'cup(c1)'
# A bad budget in the configuration is refused with the key and the file.
sed 's/"teachers"/"requestBudget": {"groundRules": 0}, "teachers"/' "$work/agent.json" >"$work/bad.json"
expect 1 'bad.json:[0-9]+:[0-9]+ \[requestBudget.groundRules\]: must be at least 1' \
  "$knowteam" agent --config "$work/bad.json"
echo "teach: all good"
