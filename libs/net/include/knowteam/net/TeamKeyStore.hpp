#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "knowteam/net/CurveKeyPair.hpp"

namespace knowteam::net {

struct TeamKey {
  std::string team;
  CurveKeyPair keys;
  std::filesystem::path file;
};

// A directory of team keys, one file per team: <dir>/<team>.key, mode 0600, holding
//   team = <name>
//   public = <Z85>
//   secret = <Z85>
// (docs/formats/team-key.md). Every member of a team holds the same pair: publishers use it as
// their CURVE server key, subscribers as their client key, and only clients with the team's
// public key are let in, so a process without the file can neither read nor join the traffic.
class TeamKeyStore {
 public:
  explicit TeamKeyStore(std::filesystem::path directory) : directory_(std::move(directory)) {}

  // $KNOWTEAM_KEY_DIR, else $XDG_CONFIG_HOME/knowteam/keys, else ~/.config/knowteam/keys.
  static std::filesystem::path defaultDirectory();

  const std::filesystem::path& directory() const { return directory_; }
  std::filesystem::path fileOf(std::string_view team) const;

  // Creates the directory (0700) and a fresh pair. Throws StateError when the team has a key
  // and `replace` is false, InputError for a bad team name, SystemError when writing fails.
  TeamKey make(std::string_view team, bool replace = false) const;
  // Throws InputError (with file and line) for a missing or malformed file.
  TeamKey load(std::string_view team) const;
  // Every readable team key, sorted by team; an empty list when the directory does not exist.
  std::vector<TeamKey> list() const;

 private:
  std::filesystem::path directory_;
};

// Team names: 1 to 64 letters, digits, '_', '-', '.'; not starting with '.'.
void checkTeamName(std::string_view team);

}  // namespace knowteam::net
