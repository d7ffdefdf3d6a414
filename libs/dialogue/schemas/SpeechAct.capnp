@0xa5d5b43812c0d01a;
# Speech acts between robots and humans (thesis §9.2; docs/formats/speech-acts.md).
using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("knowteam::dialogue::schema");

enum Performative {
  command @0;   # do something: goes to the receiver's task queue
  query @1;     # ask the receiver's knowledge base
  inform @2;    # tell: the only act that changes a knowledge base directly
}

struct SpeechAct {
  id @0 :UInt64;               # unique per sender
  answers @1 :UInt64;          # id of the act this one answers; 0 opens a dialogue
  sender @2 :UInt64;           # AgentId
  receivers @3 :List(UInt64);  # AgentIds
  performative @4 :Performative;
  timeNs @5 :Int64;            # sender's wall clock, ns since the Unix epoch
  content :union {
    program @6 :Program;       # Inform: ASP rules and facts to add
    filter @7 :Text;           # Query: template literals, e.g. "at(wildcard, kitchen)"
    extension @8 :Extension;   # Query: temporary rules, then templates over their results
    task @9 :Task;             # Command
    answer @10 :Answer;        # Inform answering a Query
    status @11 :Status;        # Inform acknowledging or refusing an Inform or a Command
    console @12 :ConsoleRequest;       # Command: the knowledge-base console (teachers only)
    consoleReply @13 :ConsoleReply;    # Inform answering a console request
  }
}

struct Program {
  text @0 :Text;
  exception @1 :Bool;          # may override earlier taught knowledge it contradicts
}

struct Extension {
  rules @0 :Text;
  templates @1 :Text;          # empty: every result of the rules
}

struct Task {
  name @0 :Text;
  parameters @1 :List(Parameter);
}

struct Parameter {
  key @0 :Text;
  value @1 :Text;
}

struct Answer {
  inAll @0 :List(Text);        # literals in every model (clingo syntax)
  inSome @1 :List(Text);       # literals in at least one model
  models @2 :UInt32;
}

struct Status {
  accepted @0 :Bool;
  reason @1 :Text;             # clingo's message, or why access was refused
}

# The knowledge-base console of `knowteam studio --kb-connect` (docs/USER_GUIDE.md): one command
# of the `knowteam kb` language, undo of the last change, or the console's state.
enum ConsoleOp {
  run @0;
  undo @1;
  state @2;
}

struct ConsoleRequest {
  op @0 :ConsoleOp;
  command @1 :Text;            # with run: the command, possibly `CMD <<END ... END`
}

struct ConsoleReply {
  ok @0 :Bool;                 # false: refused (error says why), nothing changed
  output @1 :Text;             # what the command printed
  error @2 :Text;
  history @3 :List(Text);      # the console's commands in force, oldest first
  statistics @4 :Text;         # `stats`: sizes of the ground program, queries, ...
  models @5 :Text;             # the answer sets of the latest solve, one a line
  queries @6 :List(Text);      # registered queries: "ID: what registered it"
}

# What travels over the middleware: one speech act sealed for one receiver with the sender's
# CURVE key pair (libsodium crypto_box: X25519, XSalsa20-Poly1305). Opening it proves that the
# holder of senderKey's secret wrote it, so access control rests on the sender's identity.
struct SealedAct {
  senderKey @0 :Data;          # 32 bytes
  receiverKey @1 :Data;        # 32 bytes
  nonce @2 :Data;              # 24 bytes, random
  box @3 :Data;                # the SpeechAct message, sealed
}
