// libFuzzer harness: JSON documents of kind FUZZ_KIND, read as if they sat in
// FUZZ_BASE (the folder of the bundled files of that kind, so the seeds'
// relative paths resolve). The work is in fuzz_json_document.cpp.
#include "fuzz_json_document.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      bladesail::fuzz::source_path(FUZZ_BASE) / "fuzz_input.json";
  bladesail::fuzz::json_document(FUZZ_KIND, file, data, size);
  return 0;
}
