// The `fewgrasp` program: global options, then whichever subcommands registered themselves.
#include <cxxabi.h>

#include <algorithm>
#include <iostream>
#include <typeinfo>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "command.h"
#include "fewgrasp/core/error.h"
#include "fewgrasp/pipeline/diagnostics.h"

namespace fewgrasp::cli {

std::vector<std::pair<int, CommandAdder>>& commandAdders() {
  static std::vector<std::pair<int, CommandAdder>> adders;
  return adders;
}

const plugin::Registry& registry() {
  static const plugin::Registry r = plugin::Registry::fromDefaultPath();
  return r;
}

}  // namespace fewgrasp::cli

int main(int argc, char** argv) {
  using namespace fewgrasp::cli;
  // Log to stderr so that stdout carries only results (tables, paths).
  spdlog::set_default_logger(spdlog::stderr_color_mt("fewgrasp"));
  spdlog::set_pattern("[%H:%M:%S] %^%l%$ %v");

  CLI::App app{"fewgrasp: few-shot instance grasping (IGML) with plugin policies, decoders and executors"};
  app.require_subcommand(1);
  GlobalOptions globals;
  app.add_flag_function("-v,--verbose", [&](std::int64_t n) { globals.verbosity += int(n); },
                        "More log output (-v debug, -vv trace)");
  app.add_flag_function("-q,--quiet", [&](std::int64_t n) { globals.verbosity -= int(n); },
                        "Less log output (-q warnings only, -qq errors only)");
  app.parse_complete_callback([&] {
    const int v = globals.verbosity;
    spdlog::set_level(v >= 2 ? spdlog::level::trace : v == 1 ? spdlog::level::debug
                      : v == 0 ? spdlog::level::info : v == -1 ? spdlog::level::warn : spdlog::level::err);
  });

  auto& adders = commandAdders();
  std::stable_sort(adders.begin(), adders.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, add] : adders) add(app, globals);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const fewgrasp::ValidationError& e) {
    std::cerr << "fewgrasp: error: invalid input (" << e.diagnostics().size() << " problem"
              << (e.diagnostics().size() == 1 ? "" : "s") << "):\n" << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "fewgrasp: error: " << e.what() << "\n";
    return 1;
  } catch (...) {
    // A plugin may throw anything; say so rather than abort.
    const std::type_info* t = abi::__cxa_current_exception_type();
    std::cerr << "fewgrasp: error: an exception of type " << (t ? t->name() : "unknown")
              << " that is not a std::exception (thrown by a plugin?)\n";
    return 1;
  }
  return 0;
}
