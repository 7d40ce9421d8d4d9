#pragma once
// What the libFuzzer targets share: the input as a file (the readers take paths), and the one
// outcome a reader may have on bad input besides success, thicken::InputError. Any other
// exception escapes LLVMFuzzerTestOneInput, and libFuzzer reports it as a crash.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "engine/errors.hpp"

namespace thicken::fuzz {

// A scratch folder of this process, removed at exit.
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    const char* t = std::getenv("TMPDIR");
    auto d = std::filesystem::path(t && *t ? t : "/tmp") / ("thicken-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(scratch(), ec);
    });
    return d;
  }();
  return dir;
}

// Writes the bytes to scratch()/name and returns the path.
inline std::string write_input(std::string_view name, const std::uint8_t* data, std::size_t size) {
  const std::string path = (scratch() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

// Fails the run (a crash for libFuzzer) with a message: a reader accepted input that breaks what
// its callers rely on.
[[noreturn]] inline void broken(const std::string& what) {
  std::fprintf(stderr, "thicken fuzz: accepted but broken: %s\n", what.c_str());
  std::abort();
}

// Runs f; an InputError is a correct answer to bad input, and its message must be one line.
template <class F>
void expect_input_error_or_success(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string_view m = e.what();
    if (m.empty() || m.find('\n') != std::string_view::npos)
      broken("InputError message is not one line: " + std::string(m));
  }
}

}  // namespace thicken::fuzz
