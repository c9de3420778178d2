// bladesail_docs FILE: rewrites the generated part of docs/file-formats.md
// (between the markers) from the schemas in the code. Run by `make docs`.
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/docs.hpp"
#include "core/output_file.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: bladesail_docs docs/file-formats.md\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "bladesail_docs: cannot read " << argv[1] << "\n";
    return 2;
  }
  std::stringstream text;
  text << in.rdbuf();
  const auto updated = bladesail::cli::replace_generated_section(text.str());
  if (!updated) {
    std::cerr << "bladesail_docs: " << argv[1] << " lacks the generated-section markers\n";
    return 2;
  }
  try {
    bladesail::write_file_atomic(argv[1], *updated);
  } catch (const std::exception& e) {
    std::cerr << "bladesail_docs: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
