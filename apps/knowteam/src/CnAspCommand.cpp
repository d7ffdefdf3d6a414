// knowteam cn asp: commonsense from the store as the knowledge base's ASP facts.
#include <iostream>

#include "CnOutput.hpp"
#include "knowteam/commonsense/AspTranslator.hpp"
#include "knowteam/commonsense/ConceptStore.hpp"

namespace knowteam::cli {

namespace {

namespace cs = knowteam::commonsense;

struct AspArgs {
  std::string db = "conceptnet.db";
  std::vector<std::string> queries;
  double scale = 1.0;
  std::string antonyms = "off";
  bool exact = false;
  bool normalisedMatch = false;
};

void runAsp(const AspArgs& a) {
  cs::ConceptStore store(a.db, cs::ConceptStore::Mode::ReadOnly);
  cs::TranslationOptions options;
  options.weightScale = a.scale;
  options.normalise = !a.exact;
  options.antonyms = a.antonyms == "keep-highest" ? cs::AntonymMode::KeepHighestWeight
                     : a.antonyms == "externals"  ? cs::AntonymMode::Externals
                                                  : cs::AntonymMode::Off;
  cs::AspTranslator translator(store, options);
  std::vector<cs::Edge> edges;
  for (const auto& text : a.queries) {
    auto q = cs::EdgeQuery::parse(text);
    q.normalised = a.normalisedMatch;
    q.limit = cs::EdgeQuery::kNoLimit;  // every edge of the query becomes a fact
    for (auto& e : store.query(q)) {
      edges.push_back(std::move(e));
    }
  }
  const auto t = translator.translate(edges);
  std::cout << "#program commonsenseKnowledge.\n" << t.program;
  std::cerr << t.facts << " facts, " << t.externals << " externals, " << t.dropped
            << " edges dropped, " << t.conflicts.size()
            << " antonym conflicts (antonyms: " << cs::toString(options.antonyms) << ")\n";
  for (const auto& c : t.conflicts) {
    std::cerr << "  conflict: " << translator.atom(c.heavier) << " vs "
              << translator.atom(c.lighter) << (c.tie ? " (tie)" : "") << "\n";
  }
}

}  // namespace

void addCnAspCommand(CLI::App& cn) {
  auto a = std::make_shared<AspArgs>();
  auto* asp = cn.add_subcommand(
      "asp", "Print the edges of queries as cs_<Rel>(a,b,w) facts (thesis Listing 8.1)");
  asp->add_option("queries", a->queries,
                  "Queries in the thesis's notation, e.g. 'AtLocation(cup,_)'")
      ->required();
  asp->add_option("--db", a->db, "Store file")->capture_default_str();
  asp->add_option("--weight-scale", a->scale, "w = max(1, round(weight * scale))")
      ->capture_default_str();
  asp->add_option("--antonyms", a->antonyms, "off, keep-highest or externals")
      ->check(CLI::IsMember({"off", "keep-highest", "externals"}))
      ->capture_default_str();
  asp->add_flag("--exact", a->exact, "Constants from the exact terms (no normalisation)");
  asp->add_flag("--normalised", a->normalisedMatch, "Match query concepts by normal form");
  asp->callback([a] { runAsp(*a); });
}

}  // namespace knowteam::cli
