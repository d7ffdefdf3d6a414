#include "CnOutput.hpp"

#include <cstdio>

#include "knowteam/commonsense/ConceptUri.hpp"

namespace knowteam::cli {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled) {}

void ProgressBar::update(const commonsense::ImportProgress& p) {
  if (!enabled_) {
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(100) && p.bytesRead < p.fileBytes) {
    return;
  }
  lastDraw_ = now;
  drawn_ = true;
  const double fraction =
      p.fileBytes == 0
          ? 0.0
          : std::min(1.0, static_cast<double>(p.bytesRead) / static_cast<double>(p.fileBytes));
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  const double seconds = std::chrono::duration<double>(now - start_).count();
  std::fprintf(stderr, "\r%s [%s%s] %3.0f%%  %llu lines  %llu edges  %.0f lines/s ", label_.c_str(),
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kWidth - filled), ' ').c_str(),
               fraction * 100.0, static_cast<unsigned long long>(p.lines),
               static_cast<unsigned long long>(p.added),
               seconds > 0 ? static_cast<double>(p.lines) / seconds : 0.0);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) {
    std::fputc('\n', stderr);
  }
}

void printEdges(std::ostream& out, const std::vector<commonsense::Edge>& edges) {
  for (const auto& e : edges) {
    char weight[32];
    std::snprintf(weight, sizeof weight, "%.3f", e.weight);
    out << weight << "\t" << commonsense::relationName(e.rel) << "\t" << e.start << "\t" << e.end;
    if (!e.surfaceText.empty()) {
      out << "\t" << e.surfaceText;
    }
    out << "\n";
  }
  out << edges.size() << (edges.size() == 1 ? " edge" : " edges") << "\n";
}

void printFindings(std::ostream& out, const std::vector<commonsense::Finding>& findings,
                   std::size_t pathsEach) {
  for (const auto& f : findings) {
    char score[32];
    std::snprintf(score, sizeof score, "%.3f", f.score());
    out << "  " << commonsense::displayText(f.uri) << "  (score " << score << ", " << f.paths.size()
        << (f.paths.size() == 1 ? " path)" : " paths)") << "\n";
    for (std::size_t i = 0; i < f.paths.size() && i < pathsEach; ++i) {
      out << "      " << f.paths[i].toString() << "\n";
    }
  }
  if (findings.empty()) {
    out << "  (none)\n";
  }
}

}  // namespace knowteam::cli
