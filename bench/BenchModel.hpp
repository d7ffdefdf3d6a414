#pragma once

// The model of a benchmark's plans, written inline in the canonical format: loaded through the
// real loader; a broken document ends the benchmark with its diagnostics.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "knowteam/engine/io/PlanLoader.hpp"

namespace knowteam::bench {

inline std::unique_ptr<engine::model::Model> loadModel(const nlohmann::json& document) {
  auto result = engine::io::PlanLoader().loadTexts({{"bench.plans.json", document.dump()}});
  if (!result.ok()) {
    for (const auto& d : result.diagnostics) {
      std::fprintf(stderr, "%s\n", d.toString().c_str());
    }
    std::exit(1);
  }
  return std::move(result.model);
}

}  // namespace knowteam::bench
