#include "knowteam/dialogue/IdentityFile.hpp"

#include <cstdlib>
#include <fstream>
#include <map>
#include <sys/stat.h>

#include "knowteam/core/Error.hpp"

namespace knowteam::dialogue {

namespace fs = std::filesystem;

fs::path defaultIdentityDirectory() {
  if (const char* dir = std::getenv("KNOWTEAM_IDENTITY_DIR"); dir && *dir) {
    return dir;
  }
  if (const char* config = std::getenv("XDG_CONFIG_HOME"); config && *config) {
    return fs::path(config) / "knowteam" / "identities";
  }
  const char* home = std::getenv("HOME");
  return fs::path(home ? home : ".") / ".config" / "knowteam" / "identities";
}

void saveIdentity(const fs::path& file, const Identity& identity) {
  std::error_code ec;
  if (file.has_parent_path()) {
    fs::create_directories(file.parent_path(), ec);
    if (ec) {
      throw SystemError("cannot create the directory: " + ec.message(),
                        Location(file.parent_path().string()));
    }
  }
  const fs::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::trunc);
    if (!out) {
      throw SystemError("cannot write the identity file", Location(temporary.string()));
    }
    ::chmod(temporary.c_str(), S_IRUSR | S_IWUSR);
    out << "name = " << identity.name << "\n"
        << "id = " << identity.id.toString() << "\n"
        << "public = " << identity.keys.publicKey << "\n"
        << "secret = " << identity.keys.secretKey << "\n";
    if (!out.flush()) {
      throw SystemError("cannot write the identity file", Location(temporary.string()));
    }
  }
  fs::rename(temporary, file, ec);
  if (ec) {
    throw SystemError("cannot replace the identity file: " + ec.message(), Location(file.string()));
  }
}

namespace {

struct Fields {
  fs::path file;
  std::map<std::string, std::pair<std::string, std::size_t>> values;

  const std::pair<std::string, std::size_t>& get(const char* key) const {
    auto it = values.find(key);
    if (it == values.end()) {
      throw InputError(std::string("no '") + key + "' line", Location(file.string()));
    }
    return it->second;
  }

  AgentId id() const {
    const auto& v = get("id");
    const auto parsed = AgentId::parse(v.first);
    if (!parsed || !parsed->valid()) {
      throw InputError("'" + v.first + "' is no agent id", Location(file.string(), v.second));
    }
    return *parsed;
  }
};

Fields readFields(const fs::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot open the identity file", Location(file.string()));
  }
  Fields fields{file, {}};
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) {
      throw InputError("expected 'key = value'", Location(file.string(), number));
    }
    fields.values[line.substr(0, eq)] = {line.substr(eq + 3), number};
  }
  return fields;
}

}  // namespace

Peer loadPeer(const fs::path& file, PeerRole role) {
  const Fields fields = readFields(file);
  Peer peer{fields.id(), fields.get("name").first, fields.get("public").first, role};
  try {
    net::checkZ85Key(peer.publicKey, "public key");
  } catch (const InputError& e) {
    throw InputError(e.message(), Location(file.string(), fields.get("public").second));
  }
  return peer;
}

void savePublicPart(const fs::path& file, const Identity& identity) {
  std::ofstream out(file, std::ios::trunc);
  out << "name = " << identity.name << "\n"
      << "id = " << identity.id.toString() << "\n"
      << "public = " << identity.keys.publicKey << "\n";
  if (!out.flush()) {
    throw SystemError("cannot write the public identity file", Location(file.string()));
  }
}

Identity loadIdentity(const fs::path& file) {
  const Fields fields = readFields(file);
  Identity identity;
  identity.name = fields.get("name").first;
  identity.id = fields.id();
  const auto& secret = fields.get("secret");
  try {
    identity.keys = net::CurveKeyPair::fromSecret(secret.first);
  } catch (const InputError& e) {
    throw InputError(e.message(), Location(file.string(), secret.second));
  }
  const auto& pub = fields.get("public");
  if (pub.first != identity.keys.publicKey) {
    throw InputError("the public key does not belong to the secret key",
                     Location(file.string(), pub.second));
  }
  return identity;
}

}  // namespace knowteam::dialogue
