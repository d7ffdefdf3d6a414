// knowteam plan ...: ALICA plan files from the command line.
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include "Commands.hpp"
#include "PlanRun.hpp"
#include "PlanTeam.hpp"
#include "knowteam/core/Error.hpp"
#include "knowteam/engine/io/CanonicalWriter.hpp"
#include "knowteam/engine/io/PlanLoader.hpp"

namespace knowteam::cli {

namespace {

using engine::io::LoadResult;
using engine::io::PlanLoader;

// Prints every finding; throws when the model did not load, so that the exit code is 1.
void runCheck(const std::vector<std::string>& dirs) {
  std::vector<std::filesystem::path> roots(dirs.begin(), dirs.end());
  const LoadResult result = PlanLoader().load(roots);
  for (const auto& d : result.diagnostics) {
    std::cout << d.toString() << "\n";
  }
  const std::size_t warnings = result.diagnostics.size() - result.errors();
  if (!result.ok()) {
    throw InputError(std::to_string(result.errors()) + " error(s), " + std::to_string(warnings) +
                     " warning(s) in " + std::to_string(result.files) + " plan file(s)");
  }
  const auto& m = *result.model;
  std::cout << "ok: " << result.files << " files, " << m.plans().size() << " plans, "
            << m.behaviours().size() << " behaviours, " << m.planTypes().size() << " plantypes, "
            << m.placeholders().size() << " placeholders, " << m.conditions().size()
            << " conditions, " << m.elementCount() << " elements; " << warnings << " warning(s)\n";
}

std::string describe(const engine::model::AbstractPlan& ap) {
  return std::string(engine::model::toString(ap.kind)) + " " + ap.name + " (" +
         std::to_string(ap.id) + ")";
}

void showNode(const engine::model::AbstractPlan& ap, const std::string& indent,
              std::vector<const engine::model::AbstractPlan*>& path, std::ostream& out) {
  using engine::model::AbstractPlanKind;
  out << describe(ap) << "\n";
  if (std::find(path.begin(), path.end(), &ap) != path.end()) {
    return;
  }
  path.push_back(&ap);
  if (ap.kind == AbstractPlanKind::Plan) {
    const auto& plan = static_cast<const engine::model::Plan&>(ap);
    for (std::size_t e = 0; e < plan.entryPoints.size(); ++e) {
      const auto& ep = plan.entryPoints[e];
      const bool lastEp = e + 1 == plan.entryPoints.size();
      out << indent << (lastEp ? "└─ " : "├─ ") << "task "
          << (ep.task ? ep.task->name : std::string("?")) << " [" << ep.minCardinality << ".."
          << ep.maxCardinality << "]" << (ep.successRequired ? " success required" : "") << "\n";
      const std::string epIndent = indent + (lastEp ? "   " : "│  ");
      // States reachable from this entry point, in plan order.
      std::set<const engine::model::State*> reachable;
      std::vector<const engine::model::State*> todo{ep.state};
      while (!todo.empty()) {
        const auto* s = todo.back();
        todo.pop_back();
        if (s == nullptr || !reachable.insert(s).second) {
          continue;
        }
        for (const auto* t : s->outTransitions) {
          todo.push_back(t->to);
        }
      }
      std::vector<const engine::model::State*> states;
      for (const auto& s : plan.states) {
        if (reachable.count(&s) > 0) {
          states.push_back(&s);
        }
      }
      for (std::size_t i = 0; i < states.size(); ++i) {
        const auto* s = states[i];
        const bool lastState = i + 1 == states.size();
        out << epIndent << (lastState ? "└─ " : "├─ ") << engine::model::toString(s->kind) << " "
            << s->name << " (" << s->id << ")";
        for (const auto* t : s->outTransitions) {
          out << (t == s->outTransitions.front() ? "  -> " : ", ") << t->to->name;
        }
        out << "\n";
        const std::string stateIndent = epIndent + (lastState ? "   " : "│  ");
        for (std::size_t u = 0; u < s->uses.size(); ++u) {
          const bool lastUse = u + 1 == s->uses.size();
          out << stateIndent << (lastUse ? "└─ " : "├─ ");
          showNode(*s->uses[u].abstractPlan, stateIndent + (lastUse ? "   " : "│  "), path, out);
        }
      }
    }
  } else if (ap.kind == AbstractPlanKind::PlanType) {
    const auto& type = static_cast<const engine::model::PlanType&>(ap);
    for (std::size_t i = 0; i < type.plans.size(); ++i) {
      const bool last = i + 1 == type.plans.size();
      out << indent << (last ? "└─ " : "├─ ") << (type.plans[i].activated ? "" : "(inactive) ");
      showNode(*type.plans[i].plan, indent + (last ? "   " : "│  "), path, out);
    }
  }
  path.pop_back();
}

const engine::model::Plan& findMaster(const engine::model::Model& model, const std::string& name) {
  if (const auto* p = model.planByName(name)) {
    return *p;
  }
  std::string known;
  for (const auto* p : model.masterPlans()) {
    known += (known.empty() ? "" : ", ") + p->name;
  }
  throw InputError("no plan named '" + name + "'" +
                   (known.empty() ? std::string() : "; master plans: " + known));
}

struct PlanOptions {
  std::vector<std::string> dirs;
  std::string master;
  std::string output;
  RunOptions run;
  TeamOptions team;
};

}  // namespace

void addPlanCommands(CLI::App& app) {
  auto* plan = app.add_subcommand("plan", "ALICA plans: check, show, run, team, convert");
  plan->require_subcommand(1);
  auto options = std::make_shared<PlanOptions>();

  auto* check = plan->add_subcommand(
      "check", "Load and validate plan files (directories are searched recursively)");
  check->add_option("dirs", options->dirs, "Plan directories or files")->required();
  check->callback([options] { runCheck(options->dirs); });

  auto* show = plan->add_subcommand("show", "Print the plan hierarchy below a master plan");
  show->add_option("dirs", options->dirs, "Plan directories or files")->required();
  show->add_option("--master", options->master, "Name of the top-level plan")->required();
  show->callback([options] {
    const auto model = loadPlansOrThrow(options->dirs);
    std::vector<const engine::model::AbstractPlan*> path;
    showNode(findMaster(*model, options->master), "", path, std::cout);
  });

  auto* convert =
      plan->add_subcommand("convert", "Write the loaded plans as one canonical .plans.json file");
  convert->add_option("dirs", options->dirs, "Plan directories or files")->required();
  convert->add_option("-o,--output", options->output, "Output file (*.plans.json)")->required();
  convert->callback([options] {
    const auto model = loadPlansOrThrow(options->dirs);
    engine::io::CanonicalWriter().write(*model, options->output);
    std::cout << "wrote " << options->output << "\n";
  });

  addPlanRunCommand(*plan, options->run);
  addPlanTeamCommand(*plan, options->team);
}

}  // namespace knowteam::cli
