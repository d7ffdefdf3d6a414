#include "knowteam/net/TeamKeyStore.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sys/stat.h>

#include "knowteam/core/Error.hpp"

namespace knowteam::net {
namespace fs = std::filesystem;

namespace {

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t\r");
  return std::string(text.substr(first, last - first + 1));
}

TeamKey readKeyFile(const fs::path& file) {
  std::ifstream in(file);
  if (!in) {
    throw InputError("cannot read the team key (make one with 'knowteam keys make <team>')",
                     Location(file.string()));
  }
  TeamKey key;
  key.file = file;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string text = trim(line);
    if (text.empty() || text.front() == '#') {
      continue;
    }
    const auto eq = text.find('=');
    if (eq == std::string::npos) {
      throw InputError("expected '<field> = <value>'", Location(file.string(), number));
    }
    const std::string field = trim(std::string_view(text).substr(0, eq));
    const std::string value = trim(std::string_view(text).substr(eq + 1));
    try {
      if (field == "team") {
        checkTeamName(value);
        key.team = value;
      } else if (field == "public") {
        checkZ85Key(value, "the public key");
        key.keys.publicKey = value;
      } else if (field == "secret") {
        checkZ85Key(value, "the secret key");
        key.keys.secretKey = value;
      } else {
        throw InputError("unknown field '" + field + "' (expected team, public, secret)");
      }
    } catch (const InputError& e) {
      throw InputError(e.message(), Location(file.string(), number));
    }
  }
  if (key.team.empty() || key.keys.publicKey.empty() || key.keys.secretKey.empty()) {
    throw InputError("the file needs team, public and secret", Location(file.string()));
  }
  if (CurveKeyPair::fromSecret(key.keys.secretKey).publicKey != key.keys.publicKey) {
    throw InputError("the public key does not belong to the secret key", Location(file.string()));
  }
  return key;
}

}  // namespace

void checkTeamName(std::string_view team) {
  const bool ok = !team.empty() && team.size() <= 64 && team.front() != '.' &&
                  std::all_of(team.begin(), team.end(), [](char c) {
                    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                           (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
                  });
  if (!ok) {
    throw InputError("team name '" + std::string(team) +
                     "' must be 1 to 64 letters, digits, '_', '-' or '.', not starting with '.'");
  }
}

fs::path TeamKeyStore::defaultDirectory() {
  if (const char* dir = std::getenv("KNOWTEAM_KEY_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  if (const char* config = std::getenv("XDG_CONFIG_HOME"); config != nullptr && *config != '\0') {
    return fs::path(config) / "knowteam" / "keys";
  }
  const char* home = std::getenv("HOME");
  return fs::path(home != nullptr ? home : ".") / ".config" / "knowteam" / "keys";
}

fs::path TeamKeyStore::fileOf(std::string_view team) const {
  checkTeamName(team);
  return directory_ / (std::string(team) + ".key");
}

TeamKey TeamKeyStore::make(std::string_view team, bool replace) const {
  const fs::path file = fileOf(team);
  std::error_code ec;
  if (fs::exists(file, ec) && !replace) {
    throw StateError("team '" + std::string(team) +
                         "' already has a key; pass --replace to make a new one (members holding "
                         "the old key can no longer talk to those holding the new one)",
                     Location(file.string()));
  }
  fs::create_directories(directory_, ec);
  if (ec) {
    throw SystemError("cannot create the key directory: " + ec.message(),
                      Location(directory_.string()));
  }
  fs::permissions(directory_, fs::perms::owner_all, fs::perm_options::replace, ec);

  TeamKey key{std::string(team), CurveKeyPair::generate(), file};
  // Written to a private temporary file and renamed, so a reader never sees half a key and the
  // secret is never readable by others, not even for a moment.
  const fs::path temp = file.string() + ".tmp";
  {
    const mode_t old = ::umask(077);
    std::ofstream out(temp, std::ios::trunc);
    ::umask(old);
    out << "# KnowTeam CURVE team key. Secret: whoever holds this file is a member of the team.\n"
        << "team = " << key.team << "\n"
        << "public = " << key.keys.publicKey << "\n"
        << "secret = " << key.keys.secretKey << "\n";
    out.close();
    if (!out) {
      throw SystemError("cannot write the team key", Location(temp.string()));
    }
  }
  fs::permissions(temp, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace,
                  ec);
  fs::rename(temp, file, ec);
  if (ec) {
    throw SystemError("cannot store the team key: " + ec.message(), Location(file.string()));
  }
  return key;
}

TeamKey TeamKeyStore::load(std::string_view team) const {
  TeamKey key = readKeyFile(fileOf(team));
  if (key.team != team) {
    throw InputError("the file names team '" + key.team + "', not '" + std::string(team) + "'",
                     Location(key.file.string()));
  }
  return key;
}

std::vector<TeamKey> TeamKeyStore::list() const {
  std::vector<TeamKey> keys;
  std::error_code ec;
  if (!fs::is_directory(directory_, ec)) {
    return keys;
  }
  for (const auto& entry : fs::directory_iterator(directory_, ec)) {
    if (entry.path().extension() == ".key") {
      keys.push_back(readKeyFile(entry.path()));
    }
  }
  std::sort(keys.begin(), keys.end(),
            [](const TeamKey& a, const TeamKey& b) { return a.team < b.team; });
  return keys;
}

}  // namespace knowteam::net
