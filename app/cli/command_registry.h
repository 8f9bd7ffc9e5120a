// Subcommands of nadir-cli register themselves here, one file a command
// (cmd_<name>.cpp), so adding a command touches no other file.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace nadir::cli {

// Exit status of every command: the contract scripts rely on.
enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,  // a bug or an unexpected failure inside Nadir
  kExitBadInput = 2,  // bad usage or bad input: one clear line on stderr
};

// A command sets up its options on `sub` and returns the action to run once
// the command line has been parsed.
using CommandSetup = std::function<std::function<int()>(CLI::App& sub)>;

struct CommandInfo {
  std::string name;
  std::string description;
  CommandSetup setup;
};

std::vector<CommandInfo>& command_registry();

struct RegisterCommand {
  RegisterCommand(std::string name, std::string description, CommandSetup setup) {
    command_registry().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

// Print "nadir-cli: <message>" as exactly one line on stderr, after
// flushing whatever report went to stdout, and return kExitBadInput /
// kExitInternal. Unprintable bytes (of file names: newlines, escapes, bad
// UTF-8) are escaped as \xNN; fail_internal joins a library's multi-line
// message (one_line) instead.
int fail_bad_input(const std::string& message);
int fail_internal(const std::string& message);
// The message as one printable line.
std::string one_line(std::string_view text);

}  // namespace nadir::cli
