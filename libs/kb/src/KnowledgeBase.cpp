#include "knowteam/kb/KnowledgeBase.hpp"

#include "knowteam/core/Error.hpp"

namespace knowteam::kb {

namespace {
std::vector<char const*> argv(const std::vector<std::string>& args) {
  std::vector<char const*> out;
  for (const auto& a : args) {
    out.push_back(a.c_str());
  }
  return out;
}

std::string joined(const std::vector<std::string>& messages, const char* fallback) {
  if (messages.empty()) {
    return fallback;
  }
  std::string out;
  for (const auto& m : messages) {
    out += (out.empty() ? "" : "\n") + m;
  }
  return out;
}
Clingo::Control makeControl(const std::vector<std::string>& clingoArgs, Clingo::Logger logger) {
  auto args = argv(clingoArgs);
  return Clingo::Control(Clingo::StringSpan{args.data(), args.size()}, std::move(logger), 20);
}
}  // namespace

KnowledgeBase::KnowledgeBase(std::vector<std::string> clingoArgs, Logger log)
    : log_(std::move(log)),
      control_(makeControl(clingoArgs, [this](Clingo::WarningCode, char const* message) {
        messages_.emplace_back(message);
      })) {}

void KnowledgeBase::add(std::string_view section, const std::vector<std::string>& params,
                        std::string_view program, std::string_view origin) {
  messages_.clear();
  std::string name(section);
  std::string text(program);
  // A failed Control::add leaves the Control unusable, so the text is parsed on its own first.
  try {
    Clingo::parse_program(
        text.c_str(), [](Clingo::AST::Statement const&) {},
        [this](Clingo::WarningCode, char const* message) { messages_.emplace_back(message); });
  } catch (const std::exception& e) {
    // clingo names text given to it "<string>"; say where it really came from.
    std::string message = joined(messages_, e.what());
    for (auto pos = message.find("<string>"); pos != std::string::npos;
         pos = message.find("<string>", pos + origin.size())) {
      message.replace(pos, 8, origin);
    }
    throw InputError(message, Location::ofElement(name));
  }
  messages_.clear();
  auto paramPtrs = argv(params);
  control_.add(name.c_str(), Clingo::StringSpan{paramPtrs.data(), paramPtrs.size()}, text.c_str());
  for (const auto& m : messages_) {
    log_.warn("{}: {}", origin, m);
  }
}

void KnowledgeBase::ground(std::string_view section, const std::vector<Clingo::Symbol>& args) {
  messages_.clear();
  std::string name(section);
  try {
    control_.ground({{name.c_str(), Clingo::SymbolSpan{args.data(), args.size()}}});
  } catch (const std::exception& e) {
    throw InputError(joined(messages_, e.what()), Location::ofElement(name));
  }
  for (const auto& m : messages_) {
    log_.warn("{}", m);
  }
}

SolveResult KnowledgeBase::solve(std::size_t maxModels) {
  SolveResult result;
  // clingo stops after one model by default; the limit is applied here instead.
  control_.configuration()["solve"]["models"] = "0";
  auto handle = control_.solve();
  for (const auto& m : handle) {
    Model model;
    auto symbols = m.symbols(Clingo::ShowType::Shown);
    model.symbols.assign(symbols.begin(), symbols.end());
    auto costs = m.cost();
    model.costs.assign(costs.begin(), costs.end());
    model.optimal = m.optimality_proven();
    model.number = m.number();
    result.models.push_back(std::move(model));
    if (maxModels != 0 && result.models.size() >= maxModels) {
      break;
    }
  }
  const auto summary = handle.get();
  result.satisfiable = summary.is_satisfiable();
  result.exhausted = summary.is_exhausted();
  return result;
}

}  // namespace knowteam::kb
