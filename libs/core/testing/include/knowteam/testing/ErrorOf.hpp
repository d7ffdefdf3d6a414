#pragma once

// Test support (knowteam::testing): the error a call throws.
#include <gtest/gtest.h>

#include "knowteam/core/Error.hpp"

namespace knowteam::testing {

// The InputError `f` throws; fails the test when it throws none.
template <typename F>
InputError errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("none");
}

}  // namespace knowteam::testing
