#pragma once

#include <cstddef>
#include <cstdint>

namespace knowteam::net::fuzz {

// Decodes one frame as a Subscriber would and, when it decodes, reads every field of the engine
// message it claims to be. Must never crash, hang or leak, whatever the bytes.
// Returns true when the frame decoded.
bool decodeOneFrame(const std::uint8_t* data, std::size_t size);

}  // namespace knowteam::net::fuzz
