#pragma once

#include <vector>

#include "knowteam/engine/io/Diagnostic.hpp"
#include "knowteam/engine/model/Model.hpp"

namespace knowteam::engine::io::detail {

// Checks what a single file cannot show: entry points, cardinalities, reachability, transitions
// and synchronisations within their plan, bindings, and that plans form a DAG. Tolerates
// unresolved references (they are reported already) so that every error is found in one run.
void validateModel(const model::Model& model, std::vector<Diagnostic>& diagnostics);

}  // namespace knowteam::engine::io::detail
