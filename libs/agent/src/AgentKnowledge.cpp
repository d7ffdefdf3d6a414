// The agent's knowledge base: journal, configured programs, commonsense store.
#include <fstream>
#include <sstream>

#include "AgentParts.hpp"

namespace knowteam::agent {

namespace {

std::string readProgram(const std::filesystem::path& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw InputError("is a directory, not an ASP program", Location(file.string()));
  }
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot open the ASP program", Location(file.string()));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The configured programs go in once, with the first start (a journal that holds nothing is a
// first start), as one record: a crash cannot leave half of them. Each is checked on its own
// first, so that an error names its file and line. Grounded until it was: a crash between the
// two records is made good at the next start.
void addPrograms(kb::KnowledgeBase& kb, const std::vector<std::filesystem::path>& programs) {
  if (kb.statistics().sections == 0 && !programs.empty()) {
    kb::KnowledgeBase scratch;
    std::string all, origins;
    for (const auto& program : programs) {
      const std::string text = readProgram(program);
      scratch.add("base", {}, text, program.string());
      all += text + "\n";
      origins += (origins.empty() ? "" : ", ") + program.string();
    }
    kb.add("base", {}, all, origins);
  }
  if (kb.statistics().sections > 0 && !kb.grounded("base")) {
    kb.ground("base");
  }
}

}  // namespace

// The folder of a state file (journal, act log, task log) is made on the first start.
void makeParentFolder(const std::filesystem::path& file) {
  if (file.empty() || file.parent_path().empty()) {
    return;
  }
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  if (ec) {
    throw SystemError("cannot make the folder: " + ec.message(),
                      Location(file.parent_path().string()));
  }
}

void AgentParts::openKnowledge() {
  makeParentFolder(config.knowledge.journal);
  if (config.dialogue) {
    makeParentFolder(config.dialogue->admission.actLog);
    makeParentFolder(config.dialogue->taskLog);
  }
  kb::KnowledgeBaseOptions options;
  options.journal = config.knowledge.journal;
  options.clingoArgs = config.knowledge.clingoArguments;
  options.log = log.child("kb");
  knowledge = std::make_unique<kb::KnowledgeBase>(options);
  if (const auto damage = knowledge->journalDamage()) {
    log.warn("journal damaged: {}", *damage);
  }
  addPrograms(*knowledge, config.knowledge.programs);
  if (config.commonsense) {
    commonsense = std::make_unique<commonsense::ConceptStore>(
        config.commonsense->store, commonsense::ConceptStore::Mode::ReadOnly);
  }
  knowledgeCycle = std::make_unique<KnowledgeCycle>(*knowledge, *clock,
                                                    config.knowledge.solvePeriod, log.child("kb"));
}

}  // namespace knowteam::agent
