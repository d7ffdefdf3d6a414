#include "AgentSandbox.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "TeachingSession.hpp"
#include "knowteam/core/RecordFile.hpp"
#include "knowteam/dialogue/IdentityFile.hpp"

namespace knowteam::test {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

fs::path makeTemporaryDirectory() {
  std::string pattern = (fs::temp_directory_path() / "kt-crash-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    throw std::runtime_error("cannot make a temporary directory like " + pattern);
  }
  return pattern;
}

void writeFile(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) {
    throw std::runtime_error("cannot write " + file.string());
  }
}

std::string configOf(const AgentSandbox& box, const dialogue::Identity& teacher) {
  return json{{"identity", "agent.id"},
              {"inbox", box.inbox()},
              {"outbox", box.outbox()},
              {"journal", "state/agent.journal"},
              {"programs", {"base.lp"}},
              {"peers", {{{"identity", teacher.name + ".pub"}, {"role", "human"}}}},
              {"teachers", {teacher.name}}}
      .dump(2);
}

std::uint64_t actOfTeachRecord(const json& record) {
  return json::parse(record.at("note").get<std::string>()).at("act").get<std::uint64_t>();
}

}  // namespace

AgentSandbox::AgentSandbox(const dialogue::Identity& agent, const dialogue::Identity& teacher)
    : dir_(fs::canonical(makeTemporaryDirectory())) {
  fs::create_directory(stateDir());
  dialogue::saveIdentity(dir_ / "agent.id", agent);
  dialogue::savePublicPart(dir_ / (teacher.name + ".pub"), teacher);
  writeFile(dir_ / "base.lp", kBaseProgram);
  writeFile(dir_ / "agent.json", configOf(*this, teacher));
}

AgentSandbox::~AgentSandbox() {
  if (std::getenv("KNOWTEAM_KEEP_CRASH_DIRS") == nullptr) {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
}

std::unique_ptr<ChildProcess> AgentSandbox::startAgent(
    const std::map<std::string, std::string>& environment, const std::string& logName) const {
  ChildProcess::Options options;
  options.argv = {KNOWTEAM_BINARY, "agent", "--config", (dir_ / "agent.json").string()};
  options.setEnv = environment;
  options.unsetEnvPrefixes = {"KNOWTEAM_CRASH_", "LD_PRELOAD"};
  options.stderrFile = dir_ / logName;
  return std::make_unique<ChildProcess>(options);
}

std::string AgentSandbox::log(const std::string& logName) const {
  std::ifstream in(dir_ / logName);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

RecordFileReading readRecordFile(const fs::path& file) {
  std::string header;
  std::getline(std::ifstream(file), header);
  if (header.empty()) {
    return {};
  }
  RecordFileContents contents = RecordFile::read(file, header);
  return {std::move(contents.payloads), std::move(contents.damage)};
}

std::vector<std::uint64_t> AgentSandbox::taughtActIds(std::optional<std::string>* damage) const {
  const RecordFileReading reading = readRecordFile(journal());
  std::vector<std::uint64_t> ids;
  for (const auto& payload : reading.payloads) {
    const json record = json::parse(payload);
    if (record.at("op") == "teach") {
      ids.push_back(actOfTeachRecord(record));
    }
  }
  if (damage != nullptr) {
    *damage = reading.damage;
  }
  return ids;
}

std::vector<std::uint64_t> AgentSandbox::loggedActIds(std::optional<std::string>* damage) const {
  const RecordFileReading reading = readRecordFile(actLog());
  std::vector<std::uint64_t> ids;
  for (const auto& payload : reading.payloads) {
    ids.push_back(json::parse(payload).at("act").get<std::uint64_t>());
  }
  if (damage != nullptr) {
    *damage = reading.damage;
  }
  return ids;
}

}  // namespace knowteam::test
