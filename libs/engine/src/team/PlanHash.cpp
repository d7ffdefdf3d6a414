#include "knowteam/engine/team/PlanHash.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace knowteam::engine {

namespace {

// FNV-1a, 64 bit.
class Fnv {
 public:
  void add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      byte(static_cast<unsigned char>(v >> (8 * i)));
    }
  }
  void add(const std::string& s) {
    add(s.size());
    for (const char c : s) {
      byte(static_cast<unsigned char>(c));
    }
  }
  std::uint64_t value() const { return h_; }

 private:
  void byte(unsigned char b) {
    h_ ^= b;
    h_ *= 1099511628211ULL;
  }
  std::uint64_t h_ = 14695981039346656037ULL;
};

std::uint64_t id(const model::Element* e) {
  return e == nullptr ? 0 : static_cast<std::uint64_t>(e->id);
}

std::uint64_t planPart(const model::Plan& p) {
  Fnv h;
  h.add(id(&p));
  h.add(p.name);
  for (const auto& ep : p.entryPoints) {
    h.add(id(&ep));
    h.add(id(ep.task));
    h.add(static_cast<std::uint64_t>(ep.minCardinality));
    h.add(static_cast<std::uint64_t>(ep.maxCardinality));
    h.add(id(ep.state));
  }
  for (const auto& s : p.states) {
    h.add(id(&s));
    for (const auto& u : s.uses) {
      h.add(id(u.abstractPlan));
    }
  }
  for (const auto& t : p.transitions) {
    h.add(id(&t));
    h.add(id(t.from));
    h.add(id(t.to));
    h.add(id(t.synchronisation));
  }
  return h.value();
}

}  // namespace

std::uint64_t planHash(const model::Model& model) {
  std::vector<std::uint64_t> parts;
  for (const auto& p : model.plans()) {
    parts.push_back(planPart(*p));
  }
  for (const auto& t : model.planTypes()) {
    Fnv h;
    h.add(id(t.get()));
    h.add(t->name);
    for (const auto& a : t->plans) {
      h.add(id(a.plan));
    }
    parts.push_back(h.value());
  }
  for (const auto& b : model.behaviours()) {
    Fnv h;
    h.add(id(b.get()));
    h.add(b->name);
    parts.push_back(h.value());
  }
  for (const auto& r : model.taskRepositories()) {
    for (const auto& t : r->tasks) {
      Fnv h;
      h.add(id(&t));
      h.add(t.name);
      parts.push_back(h.value());
    }
  }
  for (const auto& set : model.roleSets()) {
    for (const auto& role : set->roles) {
      Fnv h;
      h.add(id(&role));
      h.add(role.name);
      parts.push_back(h.value());
    }
  }
  std::sort(parts.begin(), parts.end());
  Fnv all;
  for (const auto v : parts) {
    all.add(v);
  }
  return all.value();
}

}  // namespace knowteam::engine
