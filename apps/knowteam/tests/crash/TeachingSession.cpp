#include "TeachingSession.hpp"

namespace knowteam::test {

namespace {

using namespace dialogue;

// Fixed once: the acts keep these ids in every run of the test, before and after any crash.
constexpr std::uint64_t kFirstActId = 0x7eac'0000'0000'0001;

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) {
    out += (out.empty() ? "" : " ") + w;
  }
  return out;
}

}  // namespace

std::vector<SessionAct> teachingSession(AgentId teacher, AgentId agent, std::int64_t timeNs) {
  std::vector<SessionAct> session = {
      {"I1 rule", {}, {"graspable(c2)"}},
      {"I2 fact", {}, {"cup(c3)"}},
      {"I3 constraint", {}, {}},
      {"I4 inconsistent", {}, {}},
      {"I5 fact", {}, {}},  // overridden by I6
      {"Q6 query", {}, {}},
      {"I7 exception", {}, {"location(c3,office)"}},
      {"C8 command", {}, {}},
      {"I9 fact", {}, {"heavy(c1)"}},
  };
  const std::vector<std::pair<Performative, Content>> contents = {
      {Performative::Inform, Program{"graspable(X) :- cup(X), not heavy(X).", false}},
      {Performative::Inform, Program{"cup(c3).", false}},
      {Performative::Inform, Program{":- broken(X), cup(X).", false}},
      {Performative::Inform, Program{"broken(c2).", false}},
      {Performative::Inform, Program{"location(c3, kitchen).", false}},
      {Performative::Query, FilterRequest{kEverythingTaught}},
      {Performative::Inform,
       Program{"location(c3, office). :- location(c3, kitchen), location(c3, office).", true}},
      {Performative::Command, Task{"bring", {{"colour", "red"}, {"to", "office"}}}},
      {Performative::Inform, Program{"heavy(c1).", false}},
  };
  for (std::size_t i = 0; i < session.size(); ++i) {
    SpeechAct& act = session[i].act;
    act.id = kFirstActId + i;
    act.sender = teacher;
    act.receivers = {agent};
    act.performative = contents[i].first;
    act.timeNs = timeNs;
    act.content = contents[i].second;
  }
  return session;
}

std::vector<std::string> expectedReplies(AgentId teacher) {
  const std::string i5 = "\"" + teacher.toString() + "-" + std::to_string(kFirstActId + 4) + "\"";
  return {
      "accepted: taught",
      "accepted: taught",
      "accepted: taught",
      "refused: refused: it would make the knowledge base inconsistent (no answer set); send it "
      "as an exception to let it override earlier taught knowledge",
      "accepted: taught",
      "answer: 1 model; in all: cup(c1) cup(c2) cup(c3) graspable(c1) graspable(c2) "
      "graspable(c3) location(c3,kitchen); in some: cup(c1) cup(c2) cup(c3) graspable(c1) "
      "graspable(c2) graspable(c3) location(c3,kitchen)",
      "accepted: taught as an exception, overriding informed(5," + i5 + ")",
      "accepted: queued as task 1",
      "accepted: taught",
  };
}

std::vector<std::string> expectedKnowledge() {
  return {"cup(c1)",
          "cup(c2)",
          "cup(c3)",
          "graspable(c2)",
          "graspable(c3)",
          "heavy(c1)",
          "location(c3,office)"};
}

std::string textOf(const Content& content) {
  if (const auto* status = std::get_if<Status>(&content)) {
    return (status->accepted ? "accepted: " : "refused: ") + status->reason;
  }
  if (const auto* answer = std::get_if<Answer>(&content)) {
    return "answer: " + std::to_string(answer->models) +
           (answer->models == 1 ? " model" : " models") + "; in all: " + joined(answer->inAll) +
           "; in some: " + joined(answer->inSome);
  }
  return "unexpected content (index " + std::to_string(content.index()) + ")";
}

}  // namespace knowteam::test
