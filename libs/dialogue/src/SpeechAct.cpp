#include "knowteam/dialogue/SpeechAct.hpp"

#include <capnp/message.h>
#include <capnp/serialize.h>

#include <chrono>
#include <cstring>

#include "knowteam/core/Error.hpp"
#include "knowteam/dialogue/schemas/SpeechAct.capnp.h"

namespace knowteam::dialogue {

namespace s = schema;

const char* toString(Performative p) {
  switch (p) {
    case Performative::Command:
      return "Command";
    case Performative::Query:
      return "Query";
    case Performative::Inform:
      return "Inform";
  }
  return "?";
}

std::int64_t wallClockNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void checkShape(const SpeechAct& act) {
  const bool ok = std::visit(
      [&](const auto& c) {
        using C = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<C, Program> || std::is_same_v<C, Answer> ||
                      std::is_same_v<C, Status> || std::is_same_v<C, ConsoleReply>) {
          return act.performative == Performative::Inform;
        } else if constexpr (std::is_same_v<C, FilterRequest> ||
                             std::is_same_v<C, ExtensionRequest>) {
          return act.performative == Performative::Query;
        } else {
          return act.performative == Performative::Command;
        }
      },
      act.content);
  if (!ok) {
    throw InputError(std::string(toString(act.performative)) + " with content it cannot carry",
                     Location::ofElement("speech act " + std::to_string(act.id)));
  }
}

std::vector<std::byte> encode(const SpeechAct& act) {
  checkShape(act);
  capnp::MallocMessageBuilder message;
  auto root = message.initRoot<s::SpeechAct>();
  root.setId(act.id);
  root.setAnswers(act.answers);
  root.setSender(act.sender.value());
  auto receivers = root.initReceivers(static_cast<unsigned>(act.receivers.size()));
  for (unsigned i = 0; i < receivers.size(); ++i) {
    receivers.set(i, act.receivers[i].value());
  }
  root.setPerformative(static_cast<s::Performative>(act.performative));
  root.setTimeNs(act.timeNs);
  auto content = root.getContent();
  std::visit(
      [&](const auto& c) {
        using C = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<C, Program>) {
          auto p = content.initProgram();
          p.setText(c.text);
          p.setException(c.exception);
        } else if constexpr (std::is_same_v<C, FilterRequest>) {
          content.setFilter(c.templates);
        } else if constexpr (std::is_same_v<C, ExtensionRequest>) {
          auto e = content.initExtension();
          e.setRules(c.rules);
          e.setTemplates(c.templates);
        } else if constexpr (std::is_same_v<C, Task>) {
          auto t = content.initTask();
          t.setName(c.name);
          auto params = t.initParameters(static_cast<unsigned>(c.parameters.size()));
          for (unsigned i = 0; i < params.size(); ++i) {
            params[i].setKey(c.parameters[i].first);
            params[i].setValue(c.parameters[i].second);
          }
        } else if constexpr (std::is_same_v<C, Answer>) {
          auto a = content.initAnswer();
          auto all = a.initInAll(static_cast<unsigned>(c.inAll.size()));
          for (unsigned i = 0; i < all.size(); ++i) {
            all.set(i, c.inAll[i]);
          }
          auto some = a.initInSome(static_cast<unsigned>(c.inSome.size()));
          for (unsigned i = 0; i < some.size(); ++i) {
            some.set(i, c.inSome[i]);
          }
          a.setModels(c.models);
        } else if constexpr (std::is_same_v<C, Status>) {
          auto st = content.initStatus();
          st.setAccepted(c.accepted);
          st.setReason(c.reason);
        } else if constexpr (std::is_same_v<C, ConsoleRequest>) {
          auto r = content.initConsole();
          r.setOp(static_cast<s::ConsoleOp>(c.op));
          r.setCommand(c.command);
        } else {
          static_assert(std::is_same_v<C, ConsoleReply>);
          auto r = content.initConsoleReply();
          r.setOk(c.ok);
          r.setOutput(c.output);
          r.setError(c.error);
          auto history = r.initHistory(static_cast<unsigned>(c.history.size()));
          for (unsigned i = 0; i < history.size(); ++i) {
            history.set(i, c.history[i]);
          }
          r.setStatistics(c.statistics);
          r.setModels(c.models);
          auto queries = r.initQueries(static_cast<unsigned>(c.queries.size()));
          for (unsigned i = 0; i < queries.size(); ++i) {
            queries.set(i, c.queries[i]);
          }
        }
      },
      act.content);
  const auto words = capnp::messageToFlatArray(message);
  const auto bytes = words.asBytes();
  std::vector<std::byte> out(bytes.size());
  std::memcpy(out.data(), bytes.begin(), bytes.size());
  return out;
}

SpeechAct decode(std::span<const std::byte> bytes) {
  if (bytes.empty() || bytes.size() % sizeof(capnp::word) != 0) {
    throw InputError("speech act of " + std::to_string(bytes.size()) +
                     " bytes is no Cap'n Proto message");
  }
  // Copy into word-aligned memory: the bytes may come from anywhere.
  kj::Array<capnp::word> words = kj::heapArray<capnp::word>(bytes.size() / sizeof(capnp::word));
  std::memcpy(words.begin(), bytes.data(), bytes.size());
  SpeechAct act;
  try {
    capnp::FlatArrayMessageReader reader(words);
    auto root = reader.getRoot<s::SpeechAct>();
    act.id = root.getId();
    act.answers = root.getAnswers();
    act.sender = AgentId(root.getSender());
    for (auto r : root.getReceivers()) {
      act.receivers.emplace_back(r);
    }
    const auto performative = static_cast<unsigned>(root.getPerformative());
    if (performative > 2) {
      throw InputError("unknown performative " + std::to_string(performative));
    }
    act.performative = static_cast<Performative>(performative);
    act.timeNs = root.getTimeNs();
    auto content = root.getContent();
    switch (content.which()) {
      case s::SpeechAct::Content::PROGRAM:
        act.content = Program{content.getProgram().getText(), content.getProgram().getException()};
        break;
      case s::SpeechAct::Content::FILTER:
        act.content = FilterRequest{content.getFilter()};
        break;
      case s::SpeechAct::Content::EXTENSION:
        act.content = ExtensionRequest{content.getExtension().getRules(),
                                       content.getExtension().getTemplates()};
        break;
      case s::SpeechAct::Content::TASK: {
        Task task{content.getTask().getName(), {}};
        for (auto p : content.getTask().getParameters()) {
          task.parameters.emplace_back(p.getKey(), p.getValue());
        }
        act.content = std::move(task);
        break;
      }
      case s::SpeechAct::Content::ANSWER: {
        Answer answer;
        for (auto l : content.getAnswer().getInAll()) {
          answer.inAll.emplace_back(l);
        }
        for (auto l : content.getAnswer().getInSome()) {
          answer.inSome.emplace_back(l);
        }
        answer.models = content.getAnswer().getModels();
        act.content = std::move(answer);
        break;
      }
      case s::SpeechAct::Content::STATUS:
        act.content = Status{content.getStatus().getAccepted(), content.getStatus().getReason()};
        break;
      case s::SpeechAct::Content::CONSOLE: {
        const auto op = static_cast<unsigned>(content.getConsole().getOp());
        if (op > 2) {
          throw InputError("unknown console operation " + std::to_string(op));
        }
        act.content = ConsoleRequest{static_cast<ConsoleOp>(op), content.getConsole().getCommand()};
        break;
      }
      case s::SpeechAct::Content::CONSOLE_REPLY: {
        const auto r = content.getConsoleReply();
        ConsoleReply reply{
            r.getOk(), r.getOutput(), r.getError(), {}, r.getStatistics(), r.getModels(), {}};
        for (auto h : r.getHistory()) {
          reply.history.emplace_back(h);
        }
        for (auto q : r.getQueries()) {
          reply.queries.emplace_back(q);
        }
        act.content = std::move(reply);
        break;
      }
      default:
        throw InputError("speech act with unknown content");
    }
  } catch (const kj::Exception& e) {
    throw InputError(std::string("malformed speech act: ") + e.getDescription().cStr());
  }
  checkShape(act);
  return act;
}

}  // namespace knowteam::dialogue
