// `fewgrasp plugins list|show`: what the registry found, and each plugin's parameters.
#include <iomanip>
#include <iostream>

#include "command.h"

namespace fewgrasp::cli {
namespace {

void listPlugins() {
  const auto& r = registry();
  const auto entries = r.entries();
  std::cout << std::left << std::setw(10) << "KIND" << std::setw(22) << "NAME" << std::setw(10) << "VERSION"
            << "LIBRARY\n";
  for (const auto* e : entries)
    std::cout << std::setw(10) << plugin::toString(e->registration.kind) << std::setw(22) << e->registration.name
              << std::setw(10) << e->registration.version << e->library.string() << "\n"
              << std::setw(32) << "" << e->registration.description << "\n";
  // Skipped libraries are listed, not fatal: the reason says what to fix.
  for (const auto& b : r.broken())
    std::cout << std::setw(10) << "BROKEN" << std::setw(22) << "-" << std::setw(10) << "-" << b.library.string() << "\n"
              << std::setw(32) << "" << b.reason << "\n";
  std::cout << entries.size() << " plugin(s)";
  if (!r.broken().empty()) std::cout << ", " << r.broken().size() << " broken librar" << (r.broken().size() == 1 ? "y" : "ies");
  std::cout << "; search path:";
  for (const auto& p : r.searchPath()) std::cout << " " << p.string();
  std::cout << "\n";
}

void showPlugin(const std::string& name) {
  const auto& r = registry();
  const plugin::PluginEntry* e = nullptr;
  const auto slash = name.find('/');
  if (slash != std::string::npos) {
    plugin::PluginKind kind;
    if (!plugin::parseKind(name.substr(0, slash), kind))
      throw InputError("'" + name.substr(0, slash) + "' is not a plugin kind; expected policy, decoder, executor, scene or planner");
    e = &r.find(kind, name.substr(slash + 1));
  } else {
    e = &r.findAnyKind(name);
  }
  const auto& reg = e->registration;
  std::cout << reg.name << " (" << plugin::toString(reg.kind) << " plugin, version " << reg.version << ")\n"
            << "  " << reg.description << "\n  library: " << e->library.string() << "\n\nParameters:\n";
  if (reg.params.specs().empty()) std::cout << "  (none)\n";
  for (const auto& s : reg.params.specs()) {
    std::cout << "  " << s.name << " : " << s.expectation()
              << (s.default_value ? " = " + plugin::toString(*s.default_value) : std::string(" (required)")) << "\n"
              << "      " << s.doc << "\n";
  }
}

void addPluginsCommand(CLI::App& app, const GlobalOptions&) {
  auto* cmd = app.add_subcommand("plugins", "List the plugins found, or show one plugin's parameters");
  cmd->require_subcommand(1);
  auto* list = cmd->add_subcommand(
      "list", "Each plugin with kind, version and library path; libraries that could not be used as BROKEN with the reason");
  list->callback(listPlugins);
  auto* show = cmd->add_subcommand("show", "One plugin's description and parameters with defaults and docs");
  auto name = std::make_shared<std::string>();
  show->add_option("NAME", *name, "Plugin name, or KIND/NAME when the name is used by several kinds")->required();
  show->callback([name] { showPlugin(*name); });
}

}  // namespace

FEWGRASP_COMMAND(90, addPluginsCommand);

}  // namespace fewgrasp::cli
