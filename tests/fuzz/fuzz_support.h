#pragma once
/// @file Shared by the libFuzzer harnesses: a per-process scratch file for readers that take
/// a path, and the rule that bad input may only end in fewgrasp's InputError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "fewgrasp/core/error.h"

namespace fewgrasp::fuzz {

/// `name` in a per-process folder (in /dev/shm when there is one: no disk writes per input).
inline std::filesystem::path scratchDir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path base = std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    auto d = base / ("fewgrasp_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path writeScratch(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path f = scratchDir() / name;
  std::ofstream(f, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return f;
}

/// Runs f; an InputError (ValidationError, PluginError, ... derive from it) is the expected
/// answer to bad input. Anything else escapes and libFuzzer reports it as a finding.
template <typename F>
void expectOnlyInputErrors(F&& f) {
  try {
    f();
  } catch (const InputError&) {
  }
}

}  // namespace fewgrasp::fuzz
