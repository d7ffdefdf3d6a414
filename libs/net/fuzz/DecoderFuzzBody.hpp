#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace knowteam::net::fuzz {

// Fuzz inputs hold the frames of one ZeroMQ message joined by this separator: an input without
// it is one frame (envelope version 1), one with it is a segmented message (version 2: the header
// frame, then one frame per segment). docs/formats/net-envelope.md.
inline constexpr std::string_view kFrameSeparator = "\xF0KT-FRAME-SEP\xF0";

// Decodes one message as a Subscriber would and, when it decodes, reads every field of the engine
// message it claims to be. Must never crash, hang or leak, whatever the bytes.
// Returns true when the message decoded.
bool decodeMessage(const std::uint8_t* data, std::size_t size);

}  // namespace knowteam::net::fuzz
