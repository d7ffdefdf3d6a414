@0xce7357bf7472ac99;
# Between the service-robot simulator and its agents and control panels (thesis §11.2.2, Fig. 11.8).
# Agents and panels publish Commands on "srsim/commands"; the simulator answers each agent on
# "srsim/agent/<id>" (its CommandResults, and its Perception every tick) and tells everyone what
# happens in the world on "srsim/events".
using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("knowteam::servicerobots::schema");

enum Direction { up @0; down @1; left @2; right @3; }
enum Colour { blue @0; red @1; yellow @2; }
enum AgentKind { robot @0; human @1; }
enum Area { kitchen @0; office @1; elsewhere @2; }

struct Cell {
  x @0 :Int32;
  y @1 :Int32;
}

# An agent's (or, for giveTask and teach, a human's) request, carried out at the next tick.
# Commands are not answered twice: a sender that hears nothing resends with a new commandId.
struct Command {
  agentId @0 :Int32;
  commandId @1 :UInt64;
  union {
    spawn @2 :Void;      # a robot on a random free cell
    spawnAt @3 :Cell;
    move @4 :Direction;
    open @5 :Int32;      # door id
    close @6 :Int32;     # door id
    pickUp @7 :Int32;    # cup id
    putDown @8 :Cell;
    giveTask @9 :Void;
    teach @10 :Text;     # ASP text
  }
}

struct CommandResult {
  tick @0 :UInt64;
  agentId @1 :Int32;
  commandId @2 :UInt64;
  command @3 :Text;
  accepted @4 :Bool;
  reason @5 :Text;     # why it was refused; nothing changed then
}

struct SeenCup {
  id @0 :Int32;
  colour @1 :Colour;
  cell @2 :Cell;
}

struct SeenDoor {
  id @0 :Int32;
  cell @1 :Cell;
  open @2 :Bool;
}

struct SeenAgent {
  id @0 :Int32;
  kind @1 :AgentKind;
  cell @2 :Cell;
}

struct Perception {
  tick @0 :UInt64;
  agentId @1 :Int32;
  position @2 :Cell;
  carrying @3 :Int32;           # cup id; -1: nothing
  visibleCells @4 :List(Cell);
  cups @5 :List(SeenCup);
  doors @6 :List(SeenDoor);
  agents @7 :List(SeenAgent);
}

struct TransportTask {
  id @0 :Int32;
  humanId @1 :Int32;
  colour @2 :Colour;
  destination @3 :Cell;
  area @4 :Area;
  givenAtTick @5 :UInt64;
}

struct WorldEvent {
  tick @0 :UInt64;
  union {
    spawned :group {
      agentId @1 :Int32;
      kind @2 :AgentKind;
      cell @3 :Cell;
    }
    beamed :group {
      cupId @4 :Int32;
      from @5 :Cell;
      to @6 :Cell;
      area @7 :Area;
    }
    taskGiven @8 :TransportTask;
    taskCompleted :group {
      taskId @9 :Int32;
      agentId @10 :Int32;
      cupId @11 :Int32;
      ticks @12 :UInt64;
    }
    taught :group {
      humanId @13 :Int32;
      asp @14 :Text;
    }
  }
}

# The whole moving world, published on "srsim/snapshot" once a simulated second (and at the first
# tick), so that a panel or agent that joins late starts from the truth, not from the objects file.
struct AgentState {
  id @0 :Int32;
  kind @1 :AgentKind;
  cell @2 :Cell;
  carrying @3 :Int32;    # cup id; -1: nothing
}

struct CupState {
  id @0 :Int32;
  colour @1 :Colour;
  cell @2 :Cell;         # where it lies, when carrier is -1
  carrier @3 :Int32;     # agent id; -1: it lies on cell
}

struct DoorState {
  id @0 :Int32;
  cell @1 :Cell;
  open @2 :Bool;
}

struct WorldSnapshot {
  tick @0 :UInt64;
  agents @1 :List(AgentState);
  cups @2 :List(CupState);
  doors @3 :List(DoorState);
  tasks @4 :List(TransportTask);   # the open transport tasks
}
