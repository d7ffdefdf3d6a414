#pragma once

namespace knowteam::launch {

// A child's standard output or standard error; the launcher prints each to its own.
enum class OutputStream { out, err };

}  // namespace knowteam::launch
