@0x85711e4e345a1380;
# The messages ALICA engines exchange (DESIGN.md §2 "engine"; fields as the ALICA lineage uses
# them). Plain data: the engine's TeamChannel adapter over libs/net encodes and decodes them.
# Agent ids are the 64-bit AgentId values of libs/core; plan element ids are the model's 64-bit ids.

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("knowteam::net::schema");

# The state ids of the sender's running-plan tree and the entry points that have succeeded.
struct PlanTreeInfo {
  senderId @0 :UInt64;
  stateIds @1 :List(Int64);       # the occupied states, depth-first (KnowTeam engines send them
                                  # flat; -1 opens a child list, -2 closes it in older engines)
  succeededEps @2 :List(Int64);
  entryPointIds @3 :List(Int64);  # the entry point held in each state's plan, parallel to stateIds
}

struct EntryPointAgents {
  entryPoint @0 :Int64;
  agents @1 :List(UInt64);
}

# The authority's task allocation for one plan instance, resolving conflicting allocations.
struct AllocationAuthorityInfo {
  senderId @0 :UInt64;
  planId @1 :Int64;
  parentState @2 :Int64;
  planType @3 :Int64;
  authority @4 :UInt64;
  entryPointAgents @5 :List(EntryPointAgents);
}

struct SyncData {
  agentId @0 :UInt64;
  transitionId @1 :Int64;
  transitionHolds @2 :Bool;
  ack @3 :Bool;
}

# One round of the synchronised-transition handshake.
struct SyncTalk {
  senderId @0 :UInt64;
  syncData @1 :List(SyncData);
  synchronisationId @2 :Int64;
}

struct SyncReady {
  senderId @0 :UInt64;
  synchronisationId @1 :Int64;
}

struct SolverVariable {
  id @0 :Int64;
  value @1 :Data;                 # the solver's own encoding of the value
}

struct SolverResult {
  senderId @0 :UInt64;
  vars @1 :List(SolverVariable);
}

struct RoleSwitch {
  senderId @0 :UInt64;
  roleId @1 :Int64;
}

# What a monitor shows about one engine.
struct EngineInfo {
  senderId @0 :UInt64;
  masterPlan @1 :Text;
  currentPlan @2 :Text;
  currentState @3 :Text;
  currentRole @4 :Text;
  currentTask @5 :Text;
  agentIdsWithMe @6 :List(UInt64);
}

# Discovery: a newcomer asks who is there; every agent answers with an announcement.
struct AgentQuery {
  senderId @0 :UInt64;
  senderSdk @1 :Text;
  planHash @2 :UInt64;
}

struct Capability {
  key @0 :Text;
  value @1 :Text;
}

struct AgentAnnouncement {
  senderId @0 :UInt64;
  senderName @1 :Text;
  senderSdk @2 :Text;
  planHash @3 :UInt64;
  roleId @4 :Int64;
  capabilities @5 :List(Capability);
}
