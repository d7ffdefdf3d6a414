#include "knowteam/agent/PluginAbi.hpp"

namespace knowteam::agent {

namespace {

// "key=value" of field `key` in `fields`, or nullopt.
std::optional<std::string> field(const std::vector<std::string>& fields, const std::string& key) {
  for (const auto& f : fields) {
    if (f.size() > key.size() && f.compare(0, key.size(), key) == 0 && f[key.size()] == '=') {
      return f.substr(key.size() + 1);
    }
  }
  return std::nullopt;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto at = text.find(separator, start);
    parts.push_back(text.substr(start, at - start));
    if (at == std::string::npos) {
      return parts;
    }
    start = at + 1;
  }
}

std::string orEmpty(const char* text) {
  return text == nullptr ? std::string() : std::string(text);
}

}  // namespace

std::optional<PluginStamp> PluginStamp::parse(const std::string& text) {
  const auto fields = split(text, ';');
  if (fields.empty() || fields.front() != "knowteam-plugin") {
    return std::nullopt;
  }
  PluginStamp stamp;
  const auto abi = field(fields, "abi");
  if (!abi || abi->empty() || abi->find_first_not_of("0123456789") != std::string::npos ||
      abi->size() > 9) {
    return std::nullopt;
  }
  stamp.abi = static_cast<unsigned>(std::stoul(*abi));
  stamp.version = field(fields, "version").value_or("");
  stamp.stdlib = field(fields, "stdlib").value_or("");
  stamp.compiler = field(fields, "compiler").value_or("");
  stamp.name = field(fields, "name").value_or("");
  return stamp;
}

PluginStamp PluginStamp::of(const PluginDescriptor& descriptor) {
  return PluginStamp{descriptor.abi, orEmpty(descriptor.version), orEmpty(descriptor.stdlib),
                     orEmpty(descriptor.compiler), orEmpty(descriptor.name)};
}

PluginStamp PluginStamp::runtime() {
  return PluginStamp{kPluginAbi, kVersion, KNOWTEAM_PLUGIN_STDLIB, KNOWTEAM_PLUGIN_COMPILER,
                     "knowteam"};
}

std::vector<std::string> incompatibilities(const PluginStamp& plugin) {
  const auto self = PluginStamp::runtime();
  std::vector<std::string> reasons;
  // A plugin inlines the headers of the KnowTeam it was built against (classes' layouts, inline
  // functions), so only the very same version can run it.
  if (plugin.version != self.version) {
    reasons.push_back("built against KnowTeam " + plugin.version + ", this is " + self.version +
                      " (rebuild the plugin against this KnowTeam)");
  }
  if (plugin.abi != self.abi) {
    reasons.push_back("built for plugin interface " + std::to_string(plugin.abi) +
                      ", this KnowTeam has plugin interface " + std::to_string(self.abi));
  }
  if (plugin.stdlib != self.stdlib) {
    reasons.push_back("built with " + plugin.stdlib + " (" + plugin.compiler +
                      "), this KnowTeam with " + self.stdlib + " (" + self.compiler + ")");
  }
  return reasons;
}

}  // namespace knowteam::agent
