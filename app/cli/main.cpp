// nadir-cli: the headless tool. Dispatches to the self-registered commands and
// turns every failure into exactly one line on stderr and an exit status
// (never a signal): usage errors, bad input and internal errors alike.
#include <cstdio>
#include <exception>
#include <map>
#include <new>
#include <opencv2/core/utils/logger.hpp>

#include "app/cli/command_registry.h"
#include "engine/common/printable_text.h"

namespace nadir::cli {

std::vector<CommandInfo>& command_registry() {
  static std::vector<CommandInfo> registry;
  return registry;
}

std::string one_line(std::string_view text) {
  std::string joined;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      if (!joined.empty() && joined.back() != ' ') joined += joined.back() == '.' ? " " : "; ";
      continue;
    }
    joined += c;
  }
  while (!joined.empty() && (joined.back() == ' ' || joined.back() == ';')) joined.pop_back();
  return printable_text(joined);
}

// Our own messages hold newlines only inside file names: those are escaped
// (\x0a), not joined.
int fail_bad_input(const std::string& message) {
  std::string_view text = message;
  while (!text.empty() && text.back() == '\n') text.remove_suffix(1);
  std::fflush(stdout);  // a report already written goes first, then the one error line
  std::fprintf(stderr, "nadir-cli: %s\n", printable_text(text).c_str());
  return kExitBadInput;
}

int fail_internal(const std::string& message) {
  std::fflush(stdout);
  std::fprintf(stderr, "nadir-cli: internal error: %s\n", one_line(message).c_str());
  return kExitInternal;
}

namespace {

const CommandInfo* find_command(const std::string& name) {
  for (const CommandInfo& c : command_registry())
    if (c.name == name) return &c;
  return nullptr;
}

// CLI11 prints its errors over two lines ("... Run with --help for more
// information."); ours is one, naming the command.
int usage_error(const CLI::ParseError& e, const std::string& command) {
  std::string what = e.what();
  if (what == "A subcommand is required")
    return fail_bad_input("a command is required (nadir-cli --help lists them)");
  const std::string where = command.empty() ? "" : command + ": ";
  return fail_bad_input(where + one_line(what) + " (nadir-cli " + command +
                        (command.empty() ? "" : " ") + "--help)");
}

}  // namespace
}  // namespace nadir::cli

int main(int argc, char** argv) {
  using namespace nadir::cli;
  // Library chatter never reaches stderr: the contract is one line of ours.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  CLI::App app{"nadir-cli: headless analysis, simulation and tracking for Nadir"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "nadir-cli 0.1.0");
  // The command named on the line, if any: CLI11 would call an unknown one
  // "A subcommand is required".
  std::string command;
  if (argc > 1 && argv[1][0] != '-') {
    command = argv[1];
    if (!find_command(command))
      return fail_bad_input("unknown command " + command + " (nadir-cli --help lists them)");
  }
  std::map<CLI::App*, std::function<int()>> actions;
  for (const CommandInfo& info : command_registry()) {
    CLI::App* sub = app.add_subcommand(info.name, info.description);
    actions[sub] = info.setup(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  } catch (const CLI::ParseError& e) {
    return usage_error(e, command);
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const std::bad_alloc&) {
    return fail_internal("out of memory");
  } catch (const std::exception& e) {
    return fail_internal(e.what());
  }
  return fail_internal("no command ran");
}
