// libFuzzer target for the plan loader: the first byte picks the kind of file, the rest is its
// text. Whatever the input, loading reports diagnostics and never crashes; a model that loads
// also survives a round trip through the canonical format.
#include <cstddef>
#include <cstdint>
#include <string>

#include "knowteam/engine/io/CanonicalWriter.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const char* const kNames[] = {"f.pml", "f.beh", "f.pty", "f.tsk",
                                       "f.rst", "f.cnd", "f.plh", "f.plans.json"};
  if (size == 0) {
    return 0;
  }
  const std::string name = kNames[data[0] % 8];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  const knowteam::engine::io::PlanLoader loader;
  const auto result = loader.loadTexts({{name, text}});
  for (const auto& d : result.diagnostics) {
    (void)d.toString();
  }
  if (result.ok()) {
    const auto canonical = knowteam::engine::io::CanonicalWriter().toJson(*result.model).dump();
    const auto again = loader.loadTexts({{"round.plans.json", canonical}});
    if (!again.ok()) {
      __builtin_trap();  // the canonical form of a loaded model must load
    }
  }
  return 0;
}
