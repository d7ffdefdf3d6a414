#include "knowteam/servicerobots/agent/SummaryPlot.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

namespace knowteam::servicerobots::agent {

void writeSummarySvg(std::ostream& out, const std::vector<SummaryBar>& bars) {
  constexpr double kWidth = 640, kHeight = 360, kLeft = 50, kBottom = 40, kTop = 30;
  double top = 1.0;
  for (const auto& b : bars)
    top = std::max({top, b.mean + b.sd, b.thesisMean + b.thesisSd});
  top = std::ceil(top / 5.0) * 5.0;
  const double plotH = kHeight - kBottom - kTop;
  const double group =
      (kWidth - kLeft - 10) / static_cast<double>(std::max<std::size_t>(1, bars.size()));
  const auto y = [&](double v) { return kTop + plotH * (1.0 - v / top); };
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<text x=\"" << kLeft << "\" y=\"18\">Seconds per task (mean ± sd): measured (blue), "
      << "thesis Figure 12.8 (grey)</text>\n";
  for (double v = 0; v <= top + 1e-9; v += 5)
    out << "<line x1=\"" << kLeft << "\" x2=\"" << kWidth - 10 << "\" y1=\"" << y(v) << "\" y2=\""
        << y(v) << "\" stroke=\"#ddd\"/><text x=\"" << kLeft - 8 << "\" y=\"" << y(v) + 4
        << "\" text-anchor=\"end\">" << v << "</text>\n";
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const auto& b = bars[i];
    const double x0 = kLeft + group * static_cast<double>(i) + group * 0.15;
    const double w = group * 0.3;
    const auto bar = [&](double x, double mean, double sd, const char* colour) {
      out << "<rect x=\"" << x << "\" y=\"" << y(mean) << "\" width=\"" << w << "\" height=\""
          << y(0) - y(mean) << "\" fill=\"" << colour << "\"/>\n"
          << "<line x1=\"" << x + w / 2 << "\" x2=\"" << x + w / 2 << "\" y1=\""
          << y(std::max(0.0, mean - sd)) << "\" y2=\"" << y(mean + sd) << "\" stroke=\"#000\"/>\n"
          << "<text x=\"" << x + w / 2 << "\" y=\"" << y(mean) - 4
          << "\" text-anchor=\"middle\" font-size=\"10\">" << std::round(mean * 100) / 100
          << "</text>\n";
    };
    bar(x0, b.mean, b.sd, "#4a7fc1");
    bar(x0 + w, b.thesisMean, b.thesisSd, "#aaa");
    out << "<text x=\"" << x0 + w << "\" y=\"" << kHeight - kBottom + 16
        << "\" text-anchor=\"middle\">" << b.label << "</text>\n";
  }
  out << "</svg>\n";
}

}  // namespace knowteam::servicerobots::agent
