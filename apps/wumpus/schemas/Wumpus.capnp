@0x8b6ede1bef6c3c2d;
# The turn-based protocol between the Wumpus simulator and its agents (thesis §11.1.3, Fig. 11.4).
# Agents publish on the topic "wumpus/server"; the simulator answers each agent on
# "wumpus/agent/<id>" and announces the end on "wumpus/all".
using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("knowteam::wumpus::schema");

enum Heading { up @0; right @1; down @2; left @3; }
enum Action { turnLeft @0; turnRight @1; move @2; shoot @3; grab @4; climb @5; }

struct Perceptions {
  breeze @0 :Bool;
  stench @1 :Bool;
  glitter @2 :Bool;
  scream @3 :Bool;
  bump @4 :Bool;
}

struct AgentStatus {
  x @0 :Int32;
  y @1 :Int32;
  heading @2 :Heading;
  hasArrow @3 :Bool;
  hasGold @4 :Bool;
  alive @5 :Bool;
  exited @6 :Bool;
  exhausted @7 :Bool;
  actions @8 :UInt32;
}

# Agent -> simulator: let me in at my ladder. Sent again until answered (PUB/SUB drops messages
# sent before a subscription arrives); the simulator answers a repeated request the same way and,
# if it is the agent's turn, repeats the YourTurn.
struct SpawnRequest {
  agentId @0 :UInt32;
}

struct SpawnResponse {
  agentId @0 :UInt32;
  accepted @1 :Bool;
  error @2 :Text;
  worldSize @3 :UInt32;
  status @4 :AgentStatus;
  perceptions @5 :Perceptions;
}

# Simulator -> agent: act now, with this turn number. informs: the Inform speech acts
# (libs/dialogue SpeechAct bytes) teammates sent since this agent's last turn, in turn order.
struct YourTurn {
  agentId @0 :UInt32;
  turn @1 :UInt64;
  informs @2 :List(Data);
}

# Agent -> simulator. Ignored (answered with accepted = false) unless it is this agent's turn and
# the turn number matches.
struct ActionRequest {
  agentId @0 :UInt32;
  turn @1 :UInt64;
  action @2 :Action;
}

# Agent -> simulator, after an accepted action's response: what the agent tells its team about
# it (an Inform speech act, libs/dialogue SpeechAct bytes; empty: nothing). The simulator relays
# it with the receivers' next YourTurn and only then notifies the next agent, so that what each
# agent knows when it acts is the same in every run.
struct Debrief {
  agentId @0 :UInt32;
  turn @1 :UInt64;
  inform @2 :Data;
}

struct ActionResponse {
  agentId @0 :UInt32;
  turn @1 :UInt64;
  accepted @2 :Bool;
  error @3 :Text;
  action @4 :Action;
  perceptions @5 :Perceptions;
  status @6 :AgentStatus;
}

struct GameOver {
  solved @0 :Bool;
  turns @1 :UInt64;
  leftWithGold @2 :UInt32;
}
