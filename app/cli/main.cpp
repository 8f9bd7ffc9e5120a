// nadir-cli: the headless tool. Dispatches to the self-registered commands and
// turns every failure into one line on stderr and an exit status (never a
// signal).
#include <cstdio>
#include <exception>
#include <map>

#include "app/cli/command_registry.h"

namespace nadir::cli {

std::vector<CommandInfo>& command_registry() {
  static std::vector<CommandInfo> registry;
  return registry;
}

int fail_bad_input(const std::string& message) {
  std::fprintf(stderr, "nadir-cli: %s\n", message.c_str());
  return kExitBadInput;
}

}  // namespace nadir::cli

int main(int argc, char** argv) {
  using namespace nadir::cli;
  CLI::App app{"nadir-cli: headless analysis, simulation and tracking for Nadir"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "nadir-cli 0.1.0");
  std::map<CLI::App*, std::function<int()>> actions;
  for (const CommandInfo& command : command_registry()) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    actions[sub] = command.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nadir-cli: internal error: %s\n", e.what());
    return kExitInternal;
  }
  return kExitInternal;
}
