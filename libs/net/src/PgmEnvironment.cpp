#include "PgmEnvironment.hpp"

#include <mutex>
#include <string>

// OpenPGM's headers are C99: `restrict` is no C++ keyword (GCC takes it anyway, Clang does not).
#define restrict __restrict
#include <pgm/pgm.h>
#undef restrict

#include "knowteam/core/Error.hpp"

namespace knowteam::net::detail {
namespace {

std::once_flag started;
std::string failure;  // written once, under `started`

}  // namespace

void startPgmOnce() noexcept {
  std::call_once(started, [] {
    pgm_error_t* error = nullptr;
    if (!pgm_init(&error)) {
      failure = error != nullptr && error->message != nullptr ? error->message : "unknown error";
      pgm_error_free(error);
    }
  });
}

void requirePgm() {
  startPgmOnce();
  if (!failure.empty()) {
    throw SystemError("cannot start OpenPGM for a multicast endpoint: " + failure);
  }
}

}  // namespace knowteam::net::detail
