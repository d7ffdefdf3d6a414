// knowteam: the one command-line tool of KnowTeam.
#include <iostream>

#include "Commands.hpp"
#include "knowteam/core/Error.hpp"

namespace {

constexpr const char* kDescription =
    "KnowTeam: symbolic knowledge and coordination for teams of autonomous robots";

void addHelpCommand(CLI::App& app) {
  auto* help = app.add_subcommand("help", "Show help for knowteam or one of its commands");
  auto topic = std::make_shared<std::vector<std::string>>();
  help->add_option("command", *topic, "Command to explain, e.g. 'kb solve'");
  help->callback([&app, topic] {
    CLI::App* target = &app;
    std::string usage = "knowteam";
    for (const auto& name : *topic) {
      CLI::App* sub = nullptr;
      try {
        sub = target->get_subcommand(name);
      } catch (const CLI::OptionNotFound&) {
        throw knowteam::InputError("no command '" + name + "'; see 'knowteam help'");
      }
      target = sub;
      usage += " " + name;
    }
    // Not App::help(): on the top-level app it shows the help of the subcommand that ran (this
    // one).
    std::cout << target->get_formatter()->make_help(target, usage, CLI::AppFormatMode::Normal);
  });
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "knowteam"};
  app.set_version_flag("--version", std::string("knowteam ") + KNOWTEAM_VERSION);
  app.require_subcommand(1);

  addHelpCommand(app);
  knowteam::cli::addKbCommands(app);
  knowteam::cli::addCnCommands(app);
  knowteam::cli::addKeysCommands(app);
  knowteam::cli::addNetCommands(app);
  knowteam::cli::addPlanCommands(app);
  knowteam::cli::addDialogueCommands(app);
  knowteam::cli::addAgentCommand(app);
  knowteam::cli::addWumpusCommands(app);
  knowteam::cli::addSrsimCommands(app);
  knowteam::cli::addSrsimExperimentCommand(*app.get_subcommand("srsim"));
  knowteam::cli::addStudioCommands(app);
  knowteam::cli::addLaunchCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    // A command that ran and reports its outcome in the exit code (knowteam teach: 1 = refused).
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // --help and --version end here with 0; every usage error exits with 2.
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const knowteam::Error& e) {
    std::cerr << "knowteam: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "knowteam: unexpected error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
