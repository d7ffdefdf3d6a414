// Fuzzes AgentId's text form: whatever parse() accepts must print back to an equal id.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "knowteam/core/AgentId.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (const auto id = knowteam::AgentId::parse(text)) {
    const auto again = knowteam::AgentId::parse(id->toString());
    if (!again || *again != *id) {
      __builtin_trap();
    }
  }
  return 0;
}
