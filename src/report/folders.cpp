#include "report/folders.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace bladesail::report {

namespace fs = std::filesystem;

std::string kind_name(FolderKind kind) {
  switch (kind) {
    case FolderKind::kRun:
      return "run";
    case FolderKind::kShol:
      return "shol";
    case FolderKind::kStudy:
      return "study";
    case FolderKind::kPareto:
      return "pareto";
    case FolderKind::kRegress:
      return "regress";
    case FolderKind::kCollection:
      break;
  }
  return "collection";
}

std::optional<FolderKind> recognize(const fs::path& dir) {
  std::error_code ec;
  const auto has = [&](const char* name) { return fs::is_regular_file(dir / name, ec); };
  if (has("regress.json")) return FolderKind::kRegress;
  if (has("study_definition.json") || has("optimum.json")) {
    return has("pareto.json") ? FolderKind::kPareto : FolderKind::kStudy;
  }
  if (has("shol.json")) return FolderKind::kShol;
  if (has("metrics.json")) return FolderKind::kRun;
  return std::nullopt;
}

namespace {

/// The subfolders of `dir` in name order, hidden ones and `skip` left out.
std::vector<fs::path> subfolders(const fs::path& dir, const fs::path& skip) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.' || !e.is_directory(ec)) continue;
    if (!skip.empty() && fs::equivalent(e.path(), skip, ec)) continue;
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The recognized folders below `dir`, `depth` levels at most.
std::vector<Folder> scan_below(const fs::path& dir, const fs::path& skip, int depth) {
  std::vector<Folder> found;
  if (depth <= 0) return found;
  for (const fs::path& sub : subfolders(dir, skip)) {
    if (const std::optional<FolderKind> kind = recognize(sub)) {
      Folder f{sub, *kind, {}};
      if (*kind == FolderKind::kRegress) f.children = scan_below(sub, skip, 1);
      found.push_back(std::move(f));
    } else {
      std::vector<Folder> below = scan_below(sub, skip, depth - 1);
      if (!below.empty()) found.push_back({sub, FolderKind::kCollection, std::move(below)});
    }
  }
  return found;
}

}  // namespace

Folder scan_folder(const fs::path& dir, const fs::path& skip) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError(dir.string(), "", "is not a folder: expected a bladesail output folder");
  }
  if (const std::optional<FolderKind> kind = recognize(dir)) {
    Folder f{dir, *kind, {}};
    if (*kind == FolderKind::kRegress) f.children = scan_below(dir, skip, 1);
    return f;
  }
  Folder f{dir, FolderKind::kCollection, scan_below(dir, skip, kMaxDepth)};
  if (f.children.empty()) {
    throw InputError(dir.string(), "",
                     "is not a bladesail output folder: expected metrics.json (run), shol.json "
                     "(shol), study_definition.json (study), regress.json (regress), or folders "
                     "holding them up to " +
                         std::to_string(kMaxDepth) + " levels below");
  }
  return f;
}

}  // namespace bladesail::report
