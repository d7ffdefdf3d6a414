// knowteam keys ...: CURVE team keys for the middleware (libs/net TeamKeyStore).
#include <iostream>

#include "Commands.hpp"
#include "knowteam/net/TeamKeyStore.hpp"

namespace knowteam::cli {

namespace {

struct KeysOptions {
  std::string team;
  std::string directory;
  bool replace = false;
};

net::TeamKeyStore storeOf(const KeysOptions& options) {
  return net::TeamKeyStore(options.directory.empty() ? net::TeamKeyStore::defaultDirectory()
                                                     : std::filesystem::path(options.directory));
}

void addDirOption(CLI::App* command, KeysOptions& options) {
  command->add_option("--dir", options.directory,
                      "Key directory (default: $KNOWTEAM_KEY_DIR, else "
                      "$XDG_CONFIG_HOME/knowteam/keys, else ~/.config/knowteam/keys)");
}

}  // namespace

void addKeysCommands(CLI::App& app) {
  auto options = std::make_shared<KeysOptions>();
  auto* keys = app.add_subcommand("keys", "Make and list CURVE team keys for encrypted traffic");
  keys->require_subcommand(1);

  auto* make = keys->add_subcommand(
      "make", "Make a team key; every member of the team needs a copy of the file");
  make->add_option("team", options->team, "Team name (letters, digits, _ - .)")->required();
  make->add_flag("--replace", options->replace, "Replace the team's existing key");
  addDirOption(make, *options);
  make->callback([options] {
    const net::TeamKey key = storeOf(*options).make(options->team, options->replace);
    std::cout << "team " << key.team << "\n"
              << "public key " << key.keys.publicKey << "\n"
              << "stored in " << key.file.string()
              << " (secret, mode 0600: copy it to every member's key directory)\n";
  });

  auto* list = keys->add_subcommand("list", "List the team keys in the key directory");
  addDirOption(list, *options);
  list->callback([options] {
    const net::TeamKeyStore store = storeOf(*options);
    const auto all = store.list();
    if (all.empty()) {
      std::cout << "no team keys in " << store.directory().string()
                << " (make one with 'knowteam keys make <team>')\n";
      return;
    }
    for (const auto& key : all) {
      std::cout << key.team << "  " << key.keys.publicKey << "  " << key.file.string() << "\n";
    }
  });
}

}  // namespace knowteam::cli
