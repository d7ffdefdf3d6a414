@0xd820251ac538417f;
# The message of bench/net_rtt (thesis §12.4): a 32-bit id and an array of 32-bit integers.

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("knowteam::bench::rtt");

struct Ping {
  id @0 :UInt32;
  payload @1 :List(Int32);
}
