#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "knowteam/solvers/csp/Tape.hpp"

using namespace knowteam::solvers::csp;

namespace {

// Central finite differences: the reference the automatic derivatives must agree with.
std::vector<double> numericGradient(Tape& tape, std::vector<double> x) {
  std::vector<double> g(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double h = 1e-6 * std::max(1.0, std::fabs(x[i]));
    const double keep = x[i];
    x[i] = keep + h;
    const double up = tape.value(x);
    x[i] = keep - h;
    const double down = tape.value(x);
    x[i] = keep;
    g[i] = (up - down) / (2 * h);
  }
  return g;
}

}  // namespace

TEST(Tape, GradientMatchesFiniteDifferencesForEveryOperation) {
  const Term x = Term::variable(0), y = Term::variable(1), z = Term::variable(2);
  const Term f = sin(x) * cos(y) + exp(z / 4.0) - log(x * x + 1.0) + sqrt(y * y + 2.0) +
                 pow(x + 3.0, 2.5) / (z * z + 1.0) - abs(x - y) + max(x, z) * 2.0 - min(y, z) +
                 pow(2.0, y) + (-x);
  Tape tape(f);
  EXPECT_EQ(tape.variablesUsed(), 3u);

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> dist(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> p{dist(rng) + 0.01, dist(rng) - 0.013, dist(rng) + 0.017};
    std::vector<double> g(3);
    const double value = tape.gradient(p, g);
    EXPECT_DOUBLE_EQ(value, tape.value(p));
    const auto expected = numericGradient(tape, p);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(g[i], expected[i], 1e-4 * std::max(1.0, std::fabs(expected[i])))
          << "d/dx" << i << " at trial " << trial;
    }
  }
}

TEST(Tape, SharedSubTermsAreCompiledOnce) {
  const Term x = Term::variable(0);
  const Term s = sin(x) * 3.0;
  Tape shared(s + s);  // x, sin, 3, *, +
  EXPECT_EQ(shared.size(), 5u);
  std::vector<double> g(1);
  shared.gradient(std::vector<double>{0.5}, g);
  EXPECT_NEAR(g[0], 6.0 * std::cos(0.5), 1e-12);
}

TEST(Tape, DeepTermsDoNotOverflowTheStack) {
  Term sum = Term::variable(0);
  for (int i = 0; i < 200000; ++i) {
    sum = sum + 1.0;
  }
  Tape tape(sum);
  EXPECT_DOUBLE_EQ(tape.value(std::vector<double>{0.5}), 200000.5);
}

TEST(Tape, RefusesTooFewValues) {
  Tape tape(Term::variable(3) + 1.0);
  EXPECT_THROW(tape.value(std::vector<double>{1.0, 2.0}), std::invalid_argument);
}

TEST(Tape, PrintsTermsReadably) {
  const Term x = Term::variable(0);
  EXPECT_EQ((x * 2.0 + sin(x)).toString(), "((x0 * 2) + sin(x0))");
}
