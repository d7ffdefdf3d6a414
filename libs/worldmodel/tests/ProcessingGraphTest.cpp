// The processing graph: the three triggers, wake-ups, dependency order, the errors of its shape,
// and nodes that throw. Time is a SimulatedClock advanced by hand.
#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <memory>
#include <thread>

#include "knowteam/core/Error.hpp"
#include "knowteam/core/SimulatedClock.hpp"
#include "knowteam/kb/KnowledgeBase.hpp"
#include "knowteam/worldmodel/WorldModel.hpp"

using namespace knowteam;
using namespace knowteam::worldmodel;
using namespace std::chrono_literals;

namespace {

class LambdaNode final : public Node {
 public:
  explicit LambdaNode(std::function<void(NodeContext&)> body) : body_(std::move(body)) {}
  void run(NodeContext& context) override { body_(context); }

 private:
  std::function<void(NodeContext&)> body_;
};

std::unique_ptr<Node> node(std::function<void(NodeContext&)> body) {
  return std::make_unique<LambdaNode>(std::move(body));
}

std::unique_ptr<Node> idle() {
  return node([](NodeContext&) {});
}

// Expects `call` to throw an InputError whose message contains every one of `parts`.
template <class Call>
void expectInputError(Call call, std::initializer_list<const char*> parts) {
  try {
    call();
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    for (const char* part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << part << "' not in: " << e.what();
    }
  }
}

struct Graph : ::testing::Test {
  SimulatedClock clock;
  std::shared_ptr<MemorySink> logs = std::make_shared<MemorySink>();
  WorldModel model{clock, {}, Logger("robot", logs)};
};

}  // namespace

TEST_F(Graph, ARateNodeRunsTenTimesInOneSecondAtTenHertz) {
  int runs = 0;
  model.addNode({"ticker", {}, {}, Trigger::rate(10)}, node([&](NodeContext&) { ++runs; }));
  for (int i = 0; i < 100; ++i) {  // steps at 0, 10, ..., 990 ms
    model.step();
    clock.advance(10ms);
  }
  EXPECT_EQ(runs, 10);
  EXPECT_EQ(model.statistics("ticker").runs, 10u);
}

TEST_F(Graph, ARateNodeRunsTenTimesAtTenHertzWhateverTheStepRate) {
  int runs = 0;
  model.addNode({"ticker", {}, {}, Trigger::rate(10)}, node([&](NodeContext&) { ++runs; }));
  for (int i = 0; i < 1000; ++i) {  // steps every millisecond for one second
    model.step();
    clock.advance(1ms);
  }
  EXPECT_EQ(runs, 10);
}

TEST_F(Graph, ARateNodeThatFallsBehindRunsOnceWithoutCatchingUp) {
  int runs = 0;
  model.addNode({"ticker", {}, {}, Trigger::rate(10)}, node([&](NodeContext&) { ++runs; }));
  model.step();          // t = 0
  clock.advance(550ms);  // five periods missed
  model.step();          // runs once
  EXPECT_EQ(runs, 2);
  model.step();
  EXPECT_EQ(runs, 2);
  clock.advance(50ms);  // 600 ms: the next due time keeps the phase
  model.step();
  EXPECT_EQ(runs, 3);
  EXPECT_EQ(model.nextWakeUp(), TimePoint{} + 700ms);
}

TEST_F(Graph, ANewInputNodeRunsOnlyAfterAnAdd) {
  auto& raw = model.addBuffer<int>("raw", 4, 0s);
  std::vector<int> seen;
  model.addNode({"reader", {"raw"}, {}, Trigger::newInput()}, node([&](NodeContext& c) {
                  seen.push_back(c.input<int>("raw").newestValid()->value);
                }));
  model.step();
  clock.advance(1s);
  model.step();
  EXPECT_TRUE(seen.empty());

  raw.add(1);
  model.step();
  model.step();
  ASSERT_EQ(seen, std::vector<int>{1});
  raw.add(2);
  raw.add(3);  // two adds before a step: one run that sees both
  model.step();
  EXPECT_EQ(seen, (std::vector<int>{1, 3}));
  EXPECT_EQ(model.nextWakeUp(), std::nullopt);
  raw.add(4);
  EXPECT_EQ(model.nextWakeUp(), clock.now());
}

TEST_F(Graph, AnOnDemandNodeRunsOnlyWhenItsOutputIsRead) {
  model.addBuffer<int>("answer", 1, 0s);
  int runs = 0;
  model.addNode({"oracle", {}, {"answer"}, Trigger::onDemand()},
                node([&](NodeContext& c) { c.output<int>("answer").add(++runs * 10); }));
  for (int i = 0; i < 5; ++i) {
    model.step();
    clock.advance(100ms);
  }
  EXPECT_EQ(runs, 0);
  EXPECT_EQ(model.read<int>("answer"), 10);
  EXPECT_EQ(model.read<int>("answer"), 10);  // same instant, nothing new: no second run
  EXPECT_EQ(runs, 1);
  clock.advance(1ms);
  EXPECT_EQ(model.read<int>("answer"), 20);
  EXPECT_EQ(model.buffer<int>("answer").newest()->value, 20);  // buffer(): no run
  EXPECT_EQ(runs, 2);
}

TEST_F(Graph, ReadingAnOnDemandChainRunsEveryOnDemandNodeUpstreamFirst) {
  auto& raw = model.addBuffer<int>("raw", 4, 0s);
  model.addBuffer<int>("doubled", 1, 0s);
  model.addBuffer<int>("plusOne", 1, 0s);
  std::vector<std::string> ran;
  model.addNode({"plusOne", {"doubled"}, {"plusOne"}, Trigger::onDemand()},
                node([&](NodeContext& c) {
                  ran.push_back("plusOne");
                  c.output<int>("plusOne").add(c.input<int>("doubled").newest()->value + 1);
                }));
  model.addNode({"double", {"raw"}, {"doubled"}, Trigger::onDemand()}, node([&](NodeContext& c) {
                  ran.push_back("double");
                  c.output<int>("doubled").add(c.input<int>("raw").newest()->value * 2);
                }));
  raw.add(20);
  model.step();
  EXPECT_TRUE(ran.empty());
  EXPECT_EQ(model.read<int>("plusOne"), 41);
  EXPECT_EQ(ran, (std::vector<std::string>{"double", "plusOne"}));
}

TEST_F(Graph, ANodeThatWritesABufferRunsBeforeTheNodesThatReadIt) {
  auto& raw = model.addBuffer<int>("raw", 4, 0s);
  model.addBuffer<int>("filtered", 4, 0s);
  std::vector<std::string> ran;
  std::optional<int> consumerSaw;
  // Added before its producer: the order comes from the buffers, not from the order of adding.
  model.addNode({"consumer", {"filtered"}, {}, Trigger::newInput()}, node([&](NodeContext& c) {
                  ran.push_back("consumer");
                  consumerSaw = c.input<int>("filtered").newest()->value;
                }));
  model.addNode({"filter", {"raw"}, {"filtered"}, Trigger::newInput()}, node([&](NodeContext& c) {
                  ran.push_back("filter");
                  c.output<int>("filtered").add(c.input<int>("raw").newest()->value + 100);
                }));
  EXPECT_EQ(model.runOrder(), (std::vector<std::string>{"filter", "consumer"}));
  raw.add(1);
  model.step();  // one step carries the value through both
  EXPECT_EQ(ran, (std::vector<std::string>{"filter", "consumer"}));
  EXPECT_EQ(consumerSaw, 101);
}

TEST_F(Graph, ACycleIsRefusedAtAddNodeNamingItsNodesAndBuffers) {
  for (const char* b : {"x", "y", "z"}) {
    model.addBuffer<int>(b, 1, 0s);
  }
  model.addNode({"a", {"x"}, {"y"}, Trigger::newInput()}, idle());
  model.addNode({"b", {"y"}, {"z"}, Trigger::newInput()}, idle());
  expectInputError(
      [&] {
        model.addNode({"c", {"z"}, {"x"}, Trigger::newInput()}, idle());
      },
      {"adding node 'c' would make a cycle: c -> a -> b -> c (through buffers x, y, z)"});
  expectInputError(
      [&] {
        model.addNode({"d", {"x"}, {"x"}, Trigger::newInput()}, idle());
      },
      {"node 'd' reads buffer 'x', which it writes itself"});
  // Refused nodes leave nothing behind: x has no writer, so another node may write it.
  model.addNode({"c", {}, {"x"}, Trigger::rate(1)}, idle());
  EXPECT_EQ(model.runOrder(), (std::vector<std::string>{"c", "a", "b"}));
}

TEST_F(Graph, TwoNodesWritingOneBufferAreRefusedAtAddNode) {
  model.addBuffer<int>("target", 1, 0s);
  model.addNode({"tracker", {}, {"target"}, Trigger::rate(5)}, idle());
  expectInputError(
      [&] {
        model.addNode({"other", {}, {"target"}, Trigger::rate(5)}, idle());
      },
      {"buffer 'target' is written by node 'tracker' already", "node 'other' cannot write it too"});
}

TEST_F(Graph, ANodeNamingABufferNobodyDeclaredIsRefusedAtAddNode) {
  model.addBuffer<int>("sightings", 1, 0s);
  expectInputError(
      [&] {
        model.addNode({"tracker", {"sighting"}, {}, Trigger::newInput()}, idle());
      },
      {"node 'tracker' reads buffer 'sighting', which no one declared (buffers: sightings)"});
  expectInputError(
      [&] {
        model.addNode({"tracker", {}, {"target"}, Trigger::rate(1)}, idle());
      },
      {"node 'tracker' writes buffer 'target', which no one declared"});
}

TEST_F(Graph, TriggersThatCouldNeverFireAndTakenNamesAreRefused) {
  model.addBuffer<int>("raw", 1, 0s);
  expectInputError(
      [&] {
        model.addNode({"n", {}, {}, Trigger::newInput()}, idle());
      },
      {"runs on new input but reads no buffer"});
  expectInputError(
      [&] {
        model.addNode({"n", {"raw"}, {}, Trigger::onDemand()}, idle());
      },
      {"runs on demand but writes no buffer"});
  EXPECT_THROW(Trigger::rate(0), InputError);
  EXPECT_THROW(Trigger::rate(-1), InputError);
  model.addNode({"n", {"raw"}, {}, Trigger::newInput()}, idle());
  expectInputError(
      [&] {
        model.addNode({"n", {"raw"}, {}, Trigger::newInput()}, idle());
      },
      {"there is a node named 'n' already"});
}

TEST_F(Graph, ANodeThatThrowsIsCountedAndLoggedOnceAndTheOthersRunOn) {
  auto& raw = model.addBuffer<int>("raw", 4, 0s);
  bool fail = true;
  int healthyRuns = 0;
  model.addNode({"broken", {"raw"}, {}, Trigger::newInput()}, node([&](NodeContext&) {
                  if (fail) {
                    throw std::runtime_error("camera unplugged");
                  }
                }));
  model.addNode({"healthy", {"raw"}, {}, Trigger::newInput()},
                node([&](NodeContext&) { ++healthyRuns; }));
  for (int i = 0; i < 5; ++i) {
    raw.add(i);
    model.step();
  }
  EXPECT_EQ(healthyRuns, 5);
  auto stats = model.statistics("broken");
  EXPECT_EQ(stats.runs, 5u);
  EXPECT_EQ(stats.errors, 5u);
  EXPECT_EQ(stats.lastError, "camera unplugged");
  EXPECT_EQ(logs->count("camera unplugged"), 1u);  // not once per step

  fail = false;
  raw.add(9);
  model.step();
  stats = model.statistics("broken");
  EXPECT_EQ(stats.errors, 5u);
  EXPECT_EQ(stats.lastError, "");
  EXPECT_EQ(logs->count("runs without error again"), 1u);
}

TEST_F(Graph, ReadingABufferANodeDidNotDeclareFailsThatRun) {
  model.addBuffer<int>("raw", 1, 0s);
  model.addBuffer<int>("secret", 1, 0s);
  model.addNode({"snoop", {"raw"}, {}, Trigger::rate(1)},
                node([](NodeContext& c) { (void)c.input<int>("secret"); }));
  model.step();
  EXPECT_NE(model.statistics("snoop").lastError.find("did not declare input 'secret'"),
            std::string::npos)
      << model.statistics("snoop").lastError;
}

TEST_F(Graph, ANodeRunsAgainAtTheTimeItAskedToWakeUp) {
  auto& raw = model.addBuffer<int>("raw", 1, 0s);
  std::vector<TimePoint> runs;
  model.addNode({"timer", {"raw"}, {}, Trigger::newInput()}, node([&](NodeContext& c) {
                  runs.push_back(c.now());
                  if (runs.size() == 1) {
                    c.wakeAt(c.now() + 300ms);
                  }
                }));
  raw.add(1);
  model.step();
  EXPECT_EQ(model.nextWakeUp(), TimePoint{} + 300ms);
  clock.advance(299ms);
  model.step();
  EXPECT_EQ(runs.size(), 1u);
  clock.advance(1ms);
  model.step();
  clock.advance(1s);
  model.step();
  EXPECT_EQ(runs, (std::vector<TimePoint>{TimePoint{}, TimePoint{} + 300ms}));
  EXPECT_EQ(model.nextWakeUp(), std::nullopt);
}

TEST_F(Graph, EveryNodeOfAStepSeesTheSameInstant) {
  model.addBuffer<int>("a", 1, 0s);
  std::vector<TimePoint> seen;
  model.addNode({"first", {}, {"a"}, Trigger::rate(1)}, node([&](NodeContext& c) {
                  seen.push_back(c.now());
                  c.output<int>("a").add(1);
                }));
  model.addNode({"second", {"a"}, {}, Trigger::newInput()},
                node([&](NodeContext& c) { seen.push_back(c.now()); }));
  clock.advance(5s);
  model.step();
  EXPECT_EQ(seen, (std::vector<TimePoint>{TimePoint{} + 5s, TimePoint{} + 5s}));
}

TEST_F(Graph, AnOnDemandNodeHandsItsExternalsOverWhenItIsRead) {
  kb::KnowledgeBase kb;
  kb.add("base", {}, "#external alarm.");
  kb.ground("base");
  WorldModel withKnowledge(clock, {&kb, nullptr});
  withKnowledge.addBuffer<int>("level", 1, 0s);
  withKnowledge.addNode({"sensor", {}, {"level"}, Trigger::onDemand()}, node([](NodeContext& c) {
                          c.output<int>("level").add(7);
                          c.knowledge().setExternal(Clingo::Id("alarm"), true);
                        }));
  withKnowledge.step();
  EXPECT_EQ(withKnowledge.knowledgeStatistics()->assignCalls, 0u);
  EXPECT_EQ(withKnowledge.read<int>("level"), 7);
  EXPECT_EQ(withKnowledge.knowledgeStatistics()->assignCalls, 1u);
  kb.solve();
  EXPECT_EQ(kb.truthValue(Clingo::Id("alarm")), kb::Truth::True);
}

TEST_F(Graph, ReadsFromAnotherThreadWhileSteppingRunOneNodeAtATime) {
  auto& raw = model.addBuffer<int>("raw", 8, 0s);
  model.addBuffer<int>("sum", 1, 0s);
  std::atomic<int> inside{0};
  std::atomic<bool> overlapped{false};
  const auto exclusive = [&](auto body) {
    if (inside.fetch_add(1) != 0) {
      overlapped = true;
    }
    body();
    inside.fetch_sub(1);
  };
  model.addNode({"sum", {"raw"}, {"sum"}, Trigger::onDemand()}, node([&](NodeContext& c) {
                  exclusive([&] {
                    int sum = 0;
                    for (const auto& e : c.input<int>("raw").validEntries(c.now())) {
                      sum += e.value;
                    }
                    c.output<int>("sum").add(sum);
                  });
                }));
  model.addNode({"count", {"raw"}, {}, Trigger::newInput()},
                node([&](NodeContext&) { exclusive([] {}); }));
  std::thread reader([&] {
    for (int i = 0; i < 2000; ++i) {
      (void)model.read<int>("sum");
    }
  });
  for (int i = 0; i < 2000; ++i) {
    raw.add(i);
    model.step();
  }
  reader.join();
  EXPECT_FALSE(overlapped.load());
  EXPECT_EQ(model.statistics("sum").errors, 0u);
}

// The idle fast path of step() must not swallow what arrives between steps: an add from another
// thread, a node added later, a wake-up, the next rate period.
TEST_F(Graph, IdleStepsRunNothingAndTheStepAfterAnyChangeRunsWhatIsDue) {
  auto& in = model.addBuffer<int>("in", 4, 0s);
  model.addBuffer<int>("out", 4, 0s);
  int readerRuns = 0, rateRuns = 0;
  model.addNode({"reader", {"in"}, {}, Trigger::newInput()},
                node([&](NodeContext&) { ++readerRuns; }));
  model.step();
  for (int i = 0; i < 5; ++i) {
    model.step();
  }
  EXPECT_EQ(readerRuns, 0);
  std::thread writer([&] { in.add(1); });
  writer.join();
  model.step();
  EXPECT_EQ(readerRuns, 1);
  model.step();
  EXPECT_EQ(readerRuns, 1);
  model.addNode({"ticker", {}, {"out"}, Trigger::rate(10)},
                node([&](NodeContext&) { ++rateRuns; }));
  model.step();  // a node added after idle steps runs at the next step
  EXPECT_EQ(rateRuns, 1);
  model.step();
  EXPECT_EQ(rateRuns, 1);
  clock.advance(100ms);
  model.step();
  EXPECT_EQ(rateRuns, 2);
}
