#pragma once
/// @file How subcommands of the `fewgrasp` program register themselves.
///
/// Each command lives in its own file in this folder and registers with
///     FEWGRASP_COMMAND(100, addMyCommand);
/// where addMyCommand(CLI::App& app, const GlobalOptions&) adds a subcommand with a callback.
/// The number orders `fewgrasp --help`. main.cpp never needs editing for a new command.
#include <functional>
#include <vector>

#include <CLI/CLI.hpp>

#include "fewgrasp/plugin/registry.h"

namespace fewgrasp::cli {

/// Options shared by every subcommand.
struct GlobalOptions {
  int verbosity = 0;  ///< -v increments, -q decrements
};

using CommandAdder = std::function<void(CLI::App&, const GlobalOptions&)>;

/// Registered commands with their order keys.
std::vector<std::pair<int, CommandAdder>>& commandAdders();

struct CommandRegistrar {
  CommandRegistrar(int order, CommandAdder adder) { commandAdders().emplace_back(order, std::move(adder)); }
};

/// The plugin registry over the default search path, created on first use.
const plugin::Registry& registry();

}  // namespace fewgrasp::cli

#define FEWGRASP_COMMAND_CAT2(a, b) a##b
#define FEWGRASP_COMMAND_CAT(a, b) FEWGRASP_COMMAND_CAT2(a, b)
#define FEWGRASP_COMMAND(order, fn) \
  static ::fewgrasp::cli::CommandRegistrar FEWGRASP_COMMAND_CAT(fewgrasp_command_, __LINE__)(order, fn)
