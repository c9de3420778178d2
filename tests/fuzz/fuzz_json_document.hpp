// The JSON document harness body, compiled once and shared by the
// fuzz_json_<kind> harnesses (see fuzz_json_document.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace bladesail::fuzz {

/// Feeds `data` as a document of `kind` read as `file` (which need not exist).
void json_document(const std::string& kind, const std::filesystem::path& file,
                   const std::uint8_t* data, std::size_t size);

}  // namespace bladesail::fuzz
