#include "knowteam/dialogue/TaskQueue.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "knowteam/core/Error.hpp"

namespace knowteam::dialogue {

namespace {

using json = nlohmann::json;
constexpr std::string_view kHeader = "knowteam-task-log 1";

json queuedRecord(const QueuedTask& t) {
  json parameters = json::array();
  for (const auto& [k, v] : t.task.parameters) {
    parameters.push_back({k, v});
  }
  return json{{"op", "queued"},
              {"number", t.number},
              {"from", t.from.value()},
              {"act", t.actId},
              {"name", t.task.name},
              {"parameters", parameters},
              {"receivedNs", t.received.time_since_epoch().count()}};
}

QueuedTask taskOf(const json& j) {
  QueuedTask t;
  t.number = j.at("number").get<std::uint64_t>();
  t.from = AgentId(j.at("from").get<std::uint64_t>());
  t.actId = j.at("act").get<std::uint64_t>();
  t.task.name = j.at("name").get<std::string>();
  for (const auto& p : j.at("parameters")) {
    t.task.parameters.emplace_back(p.at(0).get<std::string>(), p.at(1).get<std::string>());
  }
  t.received = TimePoint(Duration(j.at("receivedNs").get<std::int64_t>()));
  return t;
}

}  // namespace

TaskQueue::TaskQueue(std::filesystem::path file, bool sync) {
  const auto contents = RecordFile::read(file, kHeader);
  load(file, contents);  // before the file is touched: a record it cannot read changes nothing
  damage_ = contents.damage;
  file_.emplace(std::move(file), kHeader, contents, sync);
  std::lock_guard lock(mutex_);
  if (contents.payloads.size() > takenOrder_.size() + tasks_.size()) {
    compactLocked();  // tasks taken since the last start: their records go
  }
  waiting_.store(tasks_.size(), std::memory_order_release);
}

void TaskQueue::load(const std::filesystem::path& file, const RecordFileContents& contents) {
  for (std::size_t i = 0; i < contents.payloads.size(); ++i) {
    try {
      const json j = json::parse(contents.payloads[i]);
      const auto op = j.at("op").get<std::string>();
      if (op == "queued") {
        auto t = taskOf(j);
        numbers_[Key{t.from, t.actId}] = t.number;
        next_ = std::max(next_, t.number + 1);
        tasks_.push_back(std::move(t));
      } else if (op == "taken") {
        const auto number = j.at("number").get<std::uint64_t>();
        const auto it = std::find_if(tasks_.begin(), tasks_.end(),
                                     [&](const QueuedTask& t) { return t.number == number; });
        if (it != tasks_.end()) {
          rememberTaken(Key{it->from, it->actId}, number);
          tasks_.erase(it);
        } else {
          next_ = std::max(next_, number + 1);
        }
      } else if (op == "remembered") {
        const auto number = j.at("number").get<std::uint64_t>();
        rememberTaken(
            Key{AgentId(j.at("from").get<std::uint64_t>()), j.at("act").get<std::uint64_t>()},
            number);
        next_ = std::max(next_, number + 1);
      } else {
        throw InputError("unknown op '" + op + "'");
      }
    } catch (const std::exception& e) {
      throw InputError(std::string("not a task-log record: ") + e.what(),
                       Location{file.string(), contents.lines[i]});
    }
  }
}

void TaskQueue::rememberTaken(const Key& key, std::uint64_t number) {
  numbers_[key] = number;
  takenOrder_.push_back(key);
  if (takenOrder_.size() > kRememberedTaken) {
    numbers_.erase(takenOrder_.front());
    takenOrder_.pop_front();
  }
}

void TaskQueue::compactLocked() {
  // What is waiting, and what was taken lately: all a later start needs.
  std::vector<std::string> payloads;
  for (const auto& key : takenOrder_) {
    payloads.push_back(json{
        {"op", "remembered"},
        {"number", numbers_.at(key)},
        {"from", key.first.value()},
        {"act",
         key.second}}.dump());
  }
  for (const auto& t : tasks_) {
    payloads.push_back(queuedRecord(t).dump());
  }
  file_->rewrite(payloads, file_->nextSequence());
}

std::uint64_t TaskQueue::push(AgentId from, std::uint64_t actId, Task task, TimePoint received) {
  std::lock_guard lock(mutex_);
  if (const auto it = numbers_.find(Key{from, actId}); it != numbers_.end()) {
    return it->second;  // the same Command again: queued once
  }
  QueuedTask t{next_, from, actId, std::move(task), received};
  if (file_) {
    file_->append(queuedRecord(t).dump());  // before the Command is acknowledged
  }
  ++next_;
  numbers_[Key{from, actId}] = t.number;
  tasks_.push_back(std::move(t));
  waiting_.store(tasks_.size(), std::memory_order_release);
  return tasks_.back().number;
}

std::optional<QueuedTask> TaskQueue::next() const {
  std::lock_guard lock(mutex_);
  if (tasks_.empty()) {
    return std::nullopt;
  }
  return tasks_.front();
}

void TaskQueue::taken(std::uint64_t number) {
  std::lock_guard lock(mutex_);
  const auto it = std::find_if(tasks_.begin(), tasks_.end(),
                               [&](const QueuedTask& t) { return t.number == number; });
  if (it == tasks_.end()) {
    return;
  }
  if (file_) {
    file_->append(json{{"op", "taken"}, {"number", number}}.dump());
  }
  rememberTaken(Key{it->from, it->actId}, number);
  tasks_.erase(it);
  waiting_.store(tasks_.size(), std::memory_order_release);
}

std::optional<QueuedTask> TaskQueue::tryPop() {
  auto t = next();
  if (t) {
    taken(t->number);
  }
  return t;
}

std::size_t TaskQueue::size() const {
  std::lock_guard lock(mutex_);
  return tasks_.size();
}

}  // namespace knowteam::dialogue
