// The continuous CSP solver on a fixed suite of problems, against a Ceres baseline in the same run.
//   build/bin/bench/csp_suite [OUTDIR]      (make bench)
//
// Both solvers get the same problems and the same random start points (seeded). The baseline is
// what a Ceres user would write: one residual per required formula (its violation, the same
// function KnowTeam minimises), Levenberg-Marquardt with the domains as bounds, restarted from the
// next start point until a solution is found or the restarts are used up. A run succeeds when the
// point it returns satisfies every formula to within kAccept of violation (KnowTeam's solver stops
// only at violation exactly 0; least squares converges towards 0 without reaching it).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <ceres/ceres.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "knowteam/solvers/csp/CspSolver.hpp"
#include "knowteam/solvers/csp/Tape.hpp"

using namespace knowteam::solvers::csp;

namespace {

constexpr int kRuns = 30;      // per problem and solver, each from its own seed
constexpr int kRestarts = 20;  // start points per run
constexpr double kAccept = 1e-9;

struct Suite {
  std::string name;
  Problem problem;
};

std::vector<Suite> suite() {
  std::vector<Suite> out;
  {
    Problem p;
    Term x = p.addVariable("x", {-10, 10}), y = p.addVariable("y", {-10, 10});
    p.require(equal(x * x + y * y, 4.0));
    p.require(equal(pow(x - 3.0, 2.0) + y * y, 4.0));
    out.push_back({"two circles meet", std::move(p)});
  }
  {
    Problem p;
    Term x = p.addVariable("x", {-10, 10}), y = p.addVariable("y", {-10, 10});
    p.require(equal(sin(x) + cos(y), 1.0));
    p.require(equal(x * y, 2.0));
    out.push_back({"sin/cos system", std::move(p)});
  }
  for (int agents : {5, 8}) {
    Problem p;
    std::vector<Term> xs, ys;
    for (int i = 0; i < agents; ++i) {
      xs.push_back(p.addVariable("x" + std::to_string(i), {0, 10}));
      ys.push_back(p.addVariable("y" + std::to_string(i), {0, 10}));
    }
    for (int i = 0; i < agents; ++i) {
      for (int j = i + 1; j < agents; ++j) {
        p.require(pow(xs[i] - xs[j], 2.0) + pow(ys[i] - ys[j], 2.0) >= 9.0);
      }
    }
    out.push_back({std::to_string(agents) + " agents 3 m apart", std::move(p)});
  }
  {
    Problem p;
    Term x = p.addVariable("x", {-2, 2}), y = p.addVariable("y", {-2, 2});
    p.require(pow(1.0 - x, 2.0) + 100.0 * pow(y - x * x, 2.0) <= 1e-3);
    p.require(x * x + y * y <= 2.0);
    out.push_back({"Rosenbrock valley", std::move(p)});
  }
  {
    Problem p;
    Term x = p.addVariable("x", {-10, 10}), y = p.addVariable("y", {-10, 10});
    p.require(((x < -5.0) || (x > 5.0)) && (x * x < 36.0));
    p.require((y >= x + 1.0) || (y <= -x - 1.0));
    p.require(y * y <= 49.0);
    out.push_back({"disjunctions", std::move(p)});
  }
  {
    Problem p;
    std::vector<Term> v;
    for (int i = 0; i < 6; ++i) {
      v.push_back(p.addVariable("v" + std::to_string(i), {-5, 5}));
    }
    Term sum = 0.0;
    for (int i = 0; i < 6; ++i) {
      sum = sum + v[i] * v[i];
      p.require(v[i] * v[(i + 1) % 6] >= 0.5);
    }
    p.require(sum <= 8.0);
    out.push_back({"6-cycle products", std::move(p)});
  }
  return out;
}

// One residual per required formula, its Jacobian from KnowTeam's tape (exact derivatives).
class ViolationResidual final : public ceres::CostFunction {
 public:
  ViolationResidual(const Formula& f, int n) : tape_(violation(f)), n_(n) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(n);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    std::span<const double> x(parameters[0], static_cast<std::size_t>(n_));
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      residuals[0] =
          tape_.gradient(x, std::span<double>(jacobians[0], static_cast<std::size_t>(n_)));
    } else {
      residuals[0] = tape_.value(x);
    }
    return std::isfinite(residuals[0]);
  }

 private:
  mutable Tape tape_;
  int n_;
};

std::vector<std::vector<double>> startPoints(const Problem& p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::vector<double>> points(kRestarts, std::vector<double>(p.variableCount()));
  for (auto& point : points) {
    for (std::size_t i = 0; i < point.size(); ++i) {
      point[i] = std::uniform_real_distribution<double>(p.domain(i).lower, p.domain(i).upper)(rng);
    }
  }
  return points;
}

bool ceresRun(const Problem& p, const std::vector<std::vector<double>>& starts) {
  Tape check(violation(p.constraint()));
  for (const auto& start : starts) {
    std::vector<double> x = start;
    ceres::Problem problem;
    for (const auto& f : p.required()) {
      problem.AddResidualBlock(new ViolationResidual(f, static_cast<int>(x.size())), nullptr,
                               x.data());
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
      problem.SetParameterLowerBound(x.data(), static_cast<int>(i), p.domain(i).lower);
      problem.SetParameterUpperBound(x.data(), static_cast<int>(i), p.domain(i).upper);
    }
    ceres::Solver::Options options;
    options.max_num_iterations = 200;
    options.function_tolerance = 1e-16;
    options.gradient_tolerance = 1e-16;
    options.parameter_tolerance = 1e-16;
    options.logging_type = ceres::SILENT;
    options.num_threads = 1;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (check.value(x) <= kAccept) {
      return true;
    }
  }
  return false;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path outDir = argc > 1 ? argv[1] : "build/bench";
  std::printf("%-22s %10s %12s %10s %12s %10s\n", "problem", "ours ok", "ours ms", "ceres ok",
              "ceres ms", "time ratio");
  nlohmann::json out = {{"benchmark", "csp_suite"},
                        {"runs", kRuns},
                        {"restarts", kRestarts},
                        {"cases", nlohmann::json::array()}};
  int oursTotal = 0, ceresTotal = 0;
  for (auto& [name, problem] : suite()) {
    int oursOk = 0, ceresOk = 0;
    std::vector<double> oursMs, ceresMs;
    for (int run = 0; run < kRuns; ++run) {
      const auto starts = startPoints(problem, 1000 + static_cast<std::uint64_t>(run));
      CspOptions options;
      options.seed = 1000 + static_cast<std::uint64_t>(run);
      options.maxRestarts = kRestarts;
      auto t0 = std::chrono::steady_clock::now();
      oursOk += CspSolver(options).solve(problem, starts).satisfied ? 1 : 0;
      auto t1 = std::chrono::steady_clock::now();
      ceresOk += ceresRun(problem, starts) ? 1 : 0;
      auto t2 = std::chrono::steady_clock::now();
      oursMs.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      ceresMs.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    }
    oursTotal += oursOk;
    ceresTotal += ceresOk;
    const double ours = median(oursMs), theirs = median(ceresMs);
    std::printf("%-22s %9.0f%% %12.3f %9.0f%% %12.3f %10.2f\n", name.c_str(),
                100.0 * oursOk / kRuns, ours, 100.0 * ceresOk / kRuns, theirs, ours / theirs);
    out["cases"].push_back({{"problem", name},
                            {"ours_success", static_cast<double>(oursOk) / kRuns},
                            {"ours_median_ms", ours},
                            {"ceres_success", static_cast<double>(ceresOk) / kRuns},
                            {"ceres_median_ms", theirs},
                            {"time_ratio", ours / theirs}});
  }
  const double all = static_cast<double>(kRuns) * static_cast<double>(out["cases"].size());
  std::printf("%-22s %9.0f%% %12s %9.0f%%\n", "all", 100.0 * oursTotal / all, "",
              100.0 * ceresTotal / all);
  std::filesystem::create_directories(outDir);
  std::ofstream(outDir / "csp_suite.json") << out.dump(2) << "\n";
  std::printf("results written to %s\n", (outDir / "csp_suite.json").c_str());
  return 0;
}
