#pragma once

#include <cstdint>

#include "knowteam/engine/model/Model.hpp"

namespace knowteam::engine {

// A fingerprint of the parts of a plan set that engines must agree on to work as a team: plans,
// their entry points (task, cardinalities), states, transitions, synchronisations, plantypes,
// behaviours, tasks and roles, by id and name. Independent of file order and of comments or
// layout; engines with different hashes ignore each other.
std::uint64_t planHash(const model::Model& model);

}  // namespace knowteam::engine
