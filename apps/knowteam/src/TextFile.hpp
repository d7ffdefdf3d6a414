#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "knowteam/core/Error.hpp"

namespace knowteam::cli {

// The whole of a text file the user named; InputError naming the path if it cannot be opened.
inline std::string readTextFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw InputError("cannot open the file", Location{path});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace knowteam::cli
