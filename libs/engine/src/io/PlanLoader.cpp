#include "knowteam/engine/io/PlanLoader.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "ModelValidator.hpp"
#include "PlanFileParser.hpp"
#include "knowteam/core/Error.hpp"

namespace knowteam::engine::io {

namespace fs = std::filesystem;

bool PlanLoader::isPlanFile(const fs::path& file) {
  static const std::set<std::string> kExtensions = {".pml", ".beh", ".pty", ".tsk",
                                                    ".rst", ".cnd", ".plh", ".cfg"};
  const std::string name = file.filename().string();
  return kExtensions.count(file.extension().string()) > 0 || name.ends_with(".plans.json");
}

std::vector<fs::path> PlanLoader::findFiles(const std::vector<fs::path>& roots) {
  std::set<fs::path> found;
  for (const auto& root : roots) {
    std::error_code ec;
    if (fs::is_directory(root, ec)) {
      for (fs::recursive_directory_iterator
               it(root, fs::directory_options::skip_permission_denied, ec),
           end;
           !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && isPlanFile(it->path())) {
          found.insert(it->path().lexically_normal());
        }
      }
    } else {
      found.insert(root.lexically_normal());
    }
  }
  return {found.begin(), found.end()};
}

namespace {

// `diagnostics` is the vector the parser reports into: taken by reference, so that what resolve()
// finds lands in it.
LoadResult finish(model::ModelBuilder& builder, detail::PlanFileParser& parser,
                  std::vector<Diagnostic>& diagnostics, std::size_t files) {
  parser.resolve();
  detail::validateModel(builder.view(), diagnostics);
  // Keep each file's findings together, in the order they were found.
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.file < b.file; });
  LoadResult result;
  result.files = files;
  result.diagnostics = std::move(diagnostics);
  if (result.errors() == 0) {
    result.model = builder.finish();
  }
  return result;
}

}  // namespace

std::unique_ptr<model::Model> LoadResult::takeModel(const std::string& what) {
  if (!ok()) {
    std::string text = what + " do not load:";
    for (const auto& d : diagnostics) {
      if (d.isError()) {
        text += "\n  " + d.toString();
      }
    }
    throw InputError(text);
  }
  return std::move(model);
}

LoadResult PlanLoader::load(const std::vector<fs::path>& roots) const {
  model::ModelBuilder builder;
  std::vector<Diagnostic> diagnostics;
  detail::PlanFileParser parser(builder, diagnostics);
  for (const auto& root : roots) {
    std::error_code ec;
    if (!fs::exists(root, ec)) {
      diagnostics.push_back({Diagnostic::Severity::Error,
                             root.string(),
                             std::nullopt,
                             {},
                             "no such file or directory",
                             0,
                             0});
    }
  }
  const auto files = findFiles(roots);
  std::size_t count = 0;
  for (const auto& file : files) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      std::error_code ec;
      if (fs::exists(file, ec)) {
        diagnostics.push_back({Diagnostic::Severity::Error,
                               file.string(),
                               std::nullopt,
                               {},
                               "cannot read the file",
                               0,
                               0});
      }
      continue;
    }
    std::ostringstream text;
    text << in.rdbuf();
    parser.parseFile(file.string(), text.str());
    ++count;
  }
  if (count == 0 && diagnostics.empty()) {
    diagnostics.push_back({Diagnostic::Severity::Error,
                           {},
                           std::nullopt,
                           {},
                           "no plan files found (.pml, .beh, .pty, .tsk, .rst, .cnd, .plh, "
                           ".plans.json)",
                           0,
                           0});
  }
  return finish(builder, parser, diagnostics, count);
}

LoadResult PlanLoader::loadTexts(const std::vector<PlanText>& texts) const {
  model::ModelBuilder builder;
  std::vector<Diagnostic> diagnostics;
  detail::PlanFileParser parser(builder, diagnostics);
  for (const auto& t : texts) {
    parser.parseFile(t.name, t.text);
  }
  return finish(builder, parser, diagnostics, texts.size());
}

}  // namespace knowteam::engine::io
