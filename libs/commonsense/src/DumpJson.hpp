#pragma once

#include <string_view>

#include "knowteam/commonsense/Edge.hpp"

namespace knowteam::commonsense {

// Reads the json column of a dump line without building a document: checks that the whole text
// is one JSON object (RFC 8259, UTF-8) and takes the keys the store keeps. `weight` (a number,
// 1.0 when absent) goes to `weight`; the strings dataset, license, surfaceText, surfaceStart and
// surfaceEnd (unescaped; a value of another type is ignored) and the text of `sources` (any JSON
// value, as written) go to `edge`, whose other fields are left alone. Throws
// std::invalid_argument saying what is wrong and at which byte.
void scanDumpJson(std::string_view text, Edge& edge, double& weight);

}  // namespace knowteam::commonsense
