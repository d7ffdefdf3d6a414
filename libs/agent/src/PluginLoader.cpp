#include "knowteam/agent/PluginLoader.hpp"

#include <map>
#include <optional>
#include <set>
#include <system_error>

#include "knowteam/worldmodel/NodeRegistry.hpp"

namespace knowteam::agent {

namespace fs = std::filesystem;
using engine::ImplementationRegistry;

namespace {

// A factory as the loader registers it: the plugin's own, plus the library it lives in (kept
// loaded by every copy of the registry) and the file that registered it (for duplicates).
// `library` is declared first so that it is released after the plugin's factory is destroyed.
template <typename Factory>
struct Owned {
  std::shared_ptr<const PluginLibrary> library;  // null: not a plugin's (standard library, code)
  std::string file;
  Factory factory;
  auto operator()() const { return factory(); }
};

struct BehaviourKind {
  using Factory = ImplementationRegistry::BehaviourFactory;
  static constexpr const char* noun = "behaviour";
  static std::vector<std::string> names(const ImplementationRegistry& r) {
    return r.behaviourNames();
  }
  static const Factory* find(const ImplementationRegistry& r, const std::string& name) {
    return r.findBehaviour({name});
  }
  static void add(ImplementationRegistry& r, const std::string& name, Factory f) {
    r.addBehaviour(name, std::move(f));
  }
};

struct ConditionKind {
  using Factory = ImplementationRegistry::ConditionFactory;
  static constexpr const char* noun = "condition";
  static std::vector<std::string> names(const ImplementationRegistry& r) {
    return r.conditionNames();
  }
  static const Factory* find(const ImplementationRegistry& r, const std::string& name) {
    return r.findCondition({name});
  }
  static void add(ImplementationRegistry& r, const std::string& name, Factory f) {
    r.addCondition(name, std::move(f));
  }
};

// Name -> the file that registered it ("" when no plugin did).
template <typename Kind>
std::map<std::string, std::string> ownersOf(const ImplementationRegistry& registry) {
  std::map<std::string, std::string> owners;
  for (const auto& name : Kind::names(registry)) {
    const auto* owned =
        Kind::find(registry, name)->template target<Owned<typename Kind::Factory>>();
    owners[name] = owned == nullptr ? std::string() : owned->file;
  }
  return owners;
}

// Marks every factory of Kind that is not marked yet as registered by `file` (a plugin whose
// registration just ran, or none for what was there before): those are the names it registered
// or replaced. Replacing another plugin's is a problem; replacing the standard library's is not.
template <typename Kind>
std::vector<std::string> claim(ImplementationRegistry& registry,
                               const std::map<std::string, std::string>& before,
                               const std::shared_ptr<const PluginLibrary>& library,
                               const std::string& file, std::vector<std::string>& problems) {
  using Mark = Owned<typename Kind::Factory>;
  std::vector<std::string> claimed;
  for (const auto& name : Kind::names(registry)) {
    const auto* factory = Kind::find(registry, name);
    if (factory->template target<Mark>() != nullptr) {
      continue;
    }
    const auto previous = before.find(name);
    if (previous != before.end() && !previous->second.empty()) {
      problems.push_back(file + ": " + Kind::noun + " '" + name + "' is registered by " +
                         previous->second + " too");
    }
    Kind::add(registry, name, Mark{library, file, *factory});
    claimed.push_back(name);
  }
  return claimed;
}

// A plugin whose stamp and descriptor check out, opened, its registration not run yet.
struct OpenedPlugin {
  std::shared_ptr<const PluginLibrary> library;
  const PluginDescriptor* descriptor = nullptr;
  PluginStamp stamp;
};

std::string nameOf(const PluginStamp& stamp, const fs::path& file) {
  if (!stamp.name.empty()) {
    return stamp.name;
  }
  std::string stem = file.stem().string();
  return stem.rfind("lib", 0) == 0 ? stem.substr(3) : stem;
}

// The checks that need none of the plugin's code: the file, its ELF header and its stamp.
std::optional<PluginStamp> checkFile(const fs::path& file, std::vector<std::string>& problems) {
  const std::string where = file.string() + ": ";
  std::error_code ec;
  if (!fs::exists(file, ec)) {
    problems.push_back(where + "no such file");
    return std::nullopt;
  }
  if (!fs::is_regular_file(file, ec)) {
    problems.push_back(where + "is not a shared object (not a regular file)");
    return std::nullopt;
  }
  std::optional<PluginStamp> stamp;
  try {
    stamp = readPluginStamp(file);
  } catch (const InputError& e) {
    problems.push_back(where + e.message());
    return std::nullopt;
  }
  if (!stamp) {
    problems.push_back(where + "no registration symbol: not a KnowTeam plugin (no " +
                       kPluginSymbol + " made by KNOWTEAM_PLUGIN(function); not opened)");
    return std::nullopt;
  }
  const auto reasons = incompatibilities(*stamp);
  for (const auto& r : reasons) {
    problems.push_back(where + r + " (not opened)");
  }
  return reasons.empty() ? stamp : std::nullopt;
}

std::optional<OpenedPlugin> open(const fs::path& file, std::vector<std::string>& problems) {
  const auto stamp = checkFile(file, problems);
  if (!stamp) {
    return std::nullopt;
  }
  const std::string where = file.string() + ": ";
  std::shared_ptr<const PluginLibrary> library;
  try {
    library = std::make_shared<const PluginLibrary>(PluginLibrary::open(file));
  } catch (const InputError& e) {
    problems.push_back(where + e.message());
    return std::nullopt;
  }
  using Entry = const PluginDescriptor* (*)();
  auto* entry = reinterpret_cast<Entry>(library->symbol(kPluginSymbol));
  if (entry == nullptr) {
    problems.push_back(where + "no registration symbol " + kPluginSymbol +
                       " (made by KNOWTEAM_PLUGIN(function))");
    return std::nullopt;
  }
  const PluginDescriptor* d = entry();
  if (d == nullptr || d->abi != kPluginAbi || d->size < sizeof(PluginDescriptor) ||
      d->registerPlugin == nullptr) {
    problems.push_back(where + kPluginSymbol + " returns no descriptor of plugin interface " +
                       std::to_string(kPluginAbi));
    return std::nullopt;
  }
  const auto reasons = incompatibilities(PluginStamp::of(*d));
  for (const auto& r : reasons) {
    problems.push_back(where + r);
  }
  if (!reasons.empty()) {
    return std::nullopt;
  }
  return OpenedPlugin{std::move(library), d, PluginStamp::of(*d)};
}

// The registration function's exception as a problem (its message).
std::optional<std::string> runRegistration(const OpenedPlugin& plugin, PluginRegistrar& registrar) {
  try {
    plugin.descriptor->registerPlugin(registrar);
    return std::nullopt;
  } catch (const std::exception& e) {
    return std::string("registration failed: ") + e.what();
  } catch (...) {
    return std::string("registration failed with an exception that is no std::exception");
  }
}

// What the plugins register into until the whole set has loaded: copies of the registrar's
// registries, taken over by it only then.
struct Scratch {
  ImplementationRegistry implementations;
  std::optional<worldmodel::NodeRegistry> nodes;

  explicit Scratch(PluginRegistrar& registrar) : implementations(registrar.implementations()) {
    if (registrar.hasNodes()) {
      nodes = registrar.nodes();
    }
  }
  PluginRegistrar registrar(PluginRegistrar& original) {
    return PluginRegistrar(implementations, nodes ? &*nodes : nullptr,
                           original.hasAgent() ? &original.agent() : nullptr);
  }
  void commit(PluginRegistrar& original) {
    original.implementations() = std::move(implementations);
    if (nodes) {
      original.nodes() = std::move(*nodes);
    }
  }
  std::vector<std::string> nodeTypes() const {
    return nodes ? nodes->types() : std::vector<std::string>{};
  }
};

std::vector<std::string> added(const std::vector<std::string>& before,
                               const std::vector<std::string>& after) {
  std::vector<std::string> out;
  const std::set<std::string> old(before.begin(), before.end());
  for (const auto& a : after) {
    if (old.count(a) == 0) {
      out.push_back(a);
    }
  }
  return out;
}

// Runs the plugin's registration into the scratch registries; on an exception takes back what
// it registered and reports it. What it registered, or nullopt.
std::optional<LoadedPlugin> registerPlugin(const OpenedPlugin& plugin, const fs::path& file,
                                           Scratch& scratch, PluginRegistrar& into,
                                           std::vector<std::string>& problems) {
  const Scratch before = scratch;
  const auto behaviours = ownersOf<BehaviourKind>(scratch.implementations);
  const auto conditions = ownersOf<ConditionKind>(scratch.implementations);
  if (auto failure = runRegistration(plugin, into)) {
    problems.push_back(file.string() + ": " + *failure);
    scratch = before;
    return std::nullopt;
  }
  LoadedPlugin info{file, plugin.stamp, {}, {}, {}};
  info.stamp.name = nameOf(plugin.stamp, file);
  const std::string f = file.string();
  auto& r = scratch.implementations;
  info.behaviours = claim<BehaviourKind>(r, behaviours, plugin.library, f, problems);
  info.conditions = claim<ConditionKind>(r, conditions, plugin.library, f, problems);
  info.nodes = added(before.nodeTypes(), scratch.nodeTypes());
  return info;
}

}  // namespace

std::vector<std::string> PluginLoader::load(const std::vector<fs::path>& files,
                                            PluginRegistrar& registrar) {
  std::vector<std::string> problems;
  // Libraries whose registration ran stay loaded, whatever happens to the set: their code may
  // be referred to from beyond the scratch registries (through the agent).
  std::vector<std::shared_ptr<const PluginLibrary>> ran;
  std::vector<LoadedPlugin> loaded;
  Scratch scratch(registrar);
  claim<BehaviourKind>(scratch.implementations, {}, nullptr, {}, problems);
  claim<ConditionKind>(scratch.implementations, {}, nullptr, {}, problems);
  PluginRegistrar into = scratch.registrar(registrar);
  std::set<fs::path> seen;
  for (const auto& file : files) {
    std::error_code ec;
    const fs::path key = fs::weakly_canonical(file, ec);
    if (!seen.insert(ec ? file : key).second) {
      problems.push_back(file.string() + ": listed twice");
      continue;
    }
    auto plugin = open(file, problems);
    if (!plugin) {
      continue;
    }
    ran.push_back(plugin->library);
    auto info = registerPlugin(*plugin, file, scratch, into, problems);
    if (info) {
      loaded.push_back(std::move(*info));
    }
  }
  if (problems.empty()) {
    scratch.commit(registrar);
    plugins_.insert(plugins_.end(), loaded.begin(), loaded.end());
  }
  libraries_.insert(libraries_.end(), ran.begin(), ran.end());
  return problems;
}

void PluginLoader::loadOrThrow(const std::vector<fs::path>& files, PluginRegistrar& registrar) {
  auto problems = load(files, registrar);
  if (!problems.empty()) {
    throw PluginError(std::move(problems), files);
  }
}

}  // namespace knowteam::agent
