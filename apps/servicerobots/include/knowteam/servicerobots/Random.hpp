#pragma once

#include <cstddef>
#include <cstdint>
#include <random>

namespace knowteam::servicerobots {

// Seeded draws that are the same on every machine: the standard fixes mt19937_64's sequence but
// not its distributions, so the draws are made here.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, n), n > 0, without modulo bias.
  std::size_t below(std::size_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t v = engine_();
    while (v >= limit)
      v = engine_();
    return static_cast<std::size_t>(v % n);
  }
  // Uniform in [0, 1).
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace knowteam::servicerobots
