#include "knowteam/engine/io/Diagnostic.hpp"

#include <algorithm>

namespace knowteam::engine::io {

std::string Diagnostic::toString() const {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) {
      out += ":" + std::to_string(column);
    }
  }
  out += isError() ? ": error: " : ": warning: ";
  if (element) {
    out += "[element " + std::to_string(*element) + "] ";
  }
  if (!path.empty()) {
    out += path + ": ";
  }
  out += reason;
  return out;
}

std::size_t errorCount(const std::vector<Diagnostic>& diagnostics) {
  return static_cast<std::size_t>(std::count_if(diagnostics.begin(), diagnostics.end(),
                                                [](const Diagnostic& d) { return d.isError(); }));
}

}  // namespace knowteam::engine::io
