#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace knowteam::servicerobots::agent {

// One bar group of thesis Figure 12.8: seconds per task, measured and the thesis's.
struct SummaryBar {
  std::string label;
  double mean = 0.0, sd = 0.0;              // measured
  double thesisMean = 0.0, thesisSd = 0.0;  // thesis §12.2
};

// A self-contained SVG bar chart (mean with ±sd whiskers), measured beside the thesis.
void writeSummarySvg(std::ostream& out, const std::vector<SummaryBar>& bars);

}  // namespace knowteam::servicerobots::agent
