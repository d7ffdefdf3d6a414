@0x8b8eb2fd13a91c81;
# A message an agent publishes on a topic of its own choosing (the agent runtime's Publish
# behaviour): JSON text, on the ZeroMQ topic "topic/<name>" of the team channel. Owned by
# libs/net; docs/formats/net-envelope.md has the envelope around it.

using Cxx = import "/capnp/c++.capnp";
$Cxx.namespace("knowteam::net::schema");

struct TopicMessage {
  sender @0 :UInt64;   # the publishing agent's id
  payload @1 :Text;    # JSON
}
