@0xba27c308167f41fa;
# Message types for libs/net's tests only.

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("knowteam::net::test");

struct Position {
  x @0 :Float64;
  y @1 :Float64;
  label @2 :Text;
}

struct Greeting {
  from @0 :Text;
  count @1 :UInt32;
  payload @2 :Data;
}

struct NotHandled {
  value @0 :Int32;
}
