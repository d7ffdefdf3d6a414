#pragma once

#include <filesystem>

#include "knowteam/commonsense/DumpImporter.hpp"

namespace knowteam::commonsense {

// Reads Princeton WordNet 3.0 in its database format (data.noun, data.verb, data.adj, data.adv;
// Debian's wordnet-base installs them in /usr/share/wordnet) into the store, so that a store
// works without any ConceptNet download. Edges, in ConceptNet's vocabulary and URI shapes
// (/c/en/<lemma>/<pos>/wn/<lexicographer file>, e.g. /c/en/kitchen/n/wn/artifact):
//   Synonym  between the words of one synset (one edge per pair);
//   IsA      from each word to each word of its hypernym and instance-hypernym synsets (@, @i);
//   PartOf   from each word to each word of its part- and member-holonym synsets (#p, #m);
//   Antonym  between the words WordNet links lexically (!), one edge per pair.
// Every edge has weight 2.0 (ConceptNet's weight for WordNet edges) and the dataset
// /d/knowteam/wordnet/3.0. Re-importing adds nothing twice. A malformed line is reported with its
// file and line and skipped; a missing database throws InputError and changes nothing.
ImportReport importWordNet(ConceptStore& store,
                           const std::filesystem::path& directory = "/usr/share/wordnet",
                           const ImportOptions& options = {});

}  // namespace knowteam::commonsense
