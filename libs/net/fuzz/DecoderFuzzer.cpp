// libFuzzer entry point for the envelope decoder: `net_decoder_fuzzer fuzz/corpus`.
#include <cstddef>
#include <cstdint>

#include "DecoderFuzzBody.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  knowteam::net::fuzz::decodeMessage(data, size);
  return 0;
}
