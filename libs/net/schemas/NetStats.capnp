@0xd0e3c3bd9efbf51c;
# Counters that a KnowTeam publisher or subscriber reports about itself (libs/net StatsReporter);
# `knowteam net monitor` prints them as rates. Owned by libs/net.

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("knowteam::net::schema");

struct EndpointStats {
  name @0 :Text;          # the name the owner gave the publisher or subscriber
  kind @1 :Kind;
  addresses @2 :List(Text);
  sent @3 :UInt64;        # publishers: messages handed to ZeroMQ
  received @4 :UInt64;    # subscribers: messages delivered to a handler
  dropped @5 :UInt64;     # refused or discarded, for any reason
  bytes @6 :UInt64;       # bytes sent or received, headers included
  lost @7 :UInt64;        # subscribers: gaps in the senders' sequence numbers

  enum Kind {
    publisher @0;
    subscriber @1;
  }
}

struct NetStats {
  agent @0 :Text;         # who reports
  timeNs @1 :Int64;       # the reporter's clock, nanoseconds
  endpoints @2 :List(EndpointStats);
}
