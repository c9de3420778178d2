// Shared pieces of the libFuzzer harnesses (tests/fuzz): every harness feeds
// the bytes to one reader's parse-from-text entry point. Bad input must end in
// an InputError (the reader's clear message); any other exception escaping a
// harness, a sanitizer report, a hang or a huge allocation is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/error.hpp"

namespace bladesail::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A file in the source tree (the folder relative paths in a document resolve against).
inline std::filesystem::path source_path(const char* relative) {
  return std::filesystem::path(BLADESAIL_SOURCE_DIR) / relative;
}

/// Runs `parse` and swallows the InputError that bad input must raise.
template <class Parse>
void expect_input_error_or_success(Parse parse) {
  try {
    parse();
  } catch (const InputError&) {
  }
}

}  // namespace bladesail::fuzz
