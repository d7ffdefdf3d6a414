// Fuzzes the CSP expression parser: any text is either a formula or an InputError, never a crash,
// and a parsed formula can be lowered and evaluated.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "knowteam/core/Error.hpp"
#include "knowteam/solvers/csp/ExpressionParser.hpp"
#include "knowteam/solvers/csp/Tape.hpp"
#include "knowteam/solvers/csp/Violation.hpp"

using namespace knowteam::solvers::csp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::map<std::string, Term, std::less<>> vars{{"x", Term::variable(0)},
                                                             {"y", Term::variable(1)}};
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Formula f = ExpressionParser(vars).parseFormula(text);
    Tape tape(violation(f));
    (void)tape.value(std::vector<double>{0.5, -1.5});
  } catch (const knowteam::InputError&) {
  }
  return 0;
}
