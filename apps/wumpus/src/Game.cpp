#include "knowteam/wumpus/Game.hpp"

#include <algorithm>
#include <chrono>

#include "knowteam/dialogue/SpeechAct.hpp"

namespace knowteam::wumpus {

int GameResult::leftWithGold() const {
  return static_cast<int>(std::count_if(agents.begin(), agents.end(),
                                        [](const AgentResult& a) { return a.leftWithGold; }));
}
int GameResult::deaths() const {
  return static_cast<int>(
      std::count_if(agents.begin(), agents.end(), [](const AgentResult& a) { return a.died; }));
}

std::vector<AspAgent*> AgentPool::agents(int size, std::size_t count) {
  auto& list = bySize_[size];
  while (list.size() < count)
    list.push_back(std::make_unique<AspAgent>(size, options_));
  std::vector<AspAgent*> out;
  for (std::size_t i = 0; i < count; ++i)
    out.push_back(list[i].get());
  return out;
}

GameResult playGame(const World& world, const GameOptions& options, AgentPool* pool) {
  const auto started = std::chrono::steady_clock::now();
  AgentPool ownPool(options.agent);
  AgentPool& agentsPool = pool ? *pool : ownPool;
  Simulator sim(world, options.maxActionsPerAgent);
  auto agents = agentsPool.agents(world.size, world.spawns.size());
  std::map<int, AspAgent*> byId;
  std::uint64_t solvesBefore = 0;
  for (auto* a : agents)
    solvesBefore += a->solves();
  for (std::size_t i = 0; i < world.spawns.size(); ++i) {
    const int id = world.spawns[i].agentId;
    auto state = sim.spawn(id);
    agents[i]->begin(*state, sim.perceive(id), 0);
    byId[id] = agents[i];
  }
  sim.start();
  GameResult result;
  std::uint64_t actId = 0;
  while (auto who = sim.whoseTurn()) {
    AspAgent& agent = *byId.at(*who);
    const Action action = agent.decide();
    const auto outcome = sim.act(*who, sim.turn(), action);
    agent.observe(outcome);
    auto news = agent.takeNews();
    if (!options.sharing || news.empty())
      continue;
    std::vector<AgentId> receivers;
    for (const auto& [id, other] : byId) {
      if (id != *who)
        receivers.push_back(AgentId(static_cast<std::uint64_t>(id)));
    }
    if (receivers.empty())
      continue;
    const auto bytes =
        dialogue::encode(makeInform(AgentId(static_cast<std::uint64_t>(*who)), receivers, news,
                                    ++actId, static_cast<std::int64_t>(outcome.turn)));
    ++result.informs;
    const auto act = dialogue::decode(bytes);
    const auto heard = observationsOf(act);
    for (AgentId r : act.receivers)
      byId.at(static_cast<int>(r.value()))->learn(heard);
  }
  for (const auto& a : sim.agents()) {
    result.agents.push_back({a.id, a.leftWithGold(), a.exited, !a.alive, a.actions});
  }
  std::sort(result.agents.begin(), result.agents.end(),
            [](const AgentResult& a, const AgentResult& b) { return a.id < b.id; });
  result.solved = result.leftWithGold() > 0;
  result.turns = sim.history().size();
  for (const auto& [id, a] : byId)
    result.solves += a->solves();
  result.solves -= solvesBefore;
  result.history = sim.history();
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace knowteam::wumpus
