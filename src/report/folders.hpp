// Recognizing bladesail output folders by the files in them: a run folder
// holds metrics.json, a SHOL folder shol.json, a study folder
// study_definition.json or optimum.json (the study folders of `bladesail
// regress --out` have no definition; a Pareto study also pareto.json), a
// regression folder regress.json. A folder holding none of these is a collection when
// folders below it (up to kMaxDepth levels, hidden folders skipped) are
// recognized. A regression folder's study folders (DIR/<file stem>/) are its
// children; the other kinds are leaves (a SHOL folder's per-design
// subfolders belong to it).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace bladesail::report {

enum class FolderKind { kRun, kShol, kStudy, kPareto, kRegress, kCollection };

/// "run", "shol", "study", "pareto", "regress", "collection".
std::string kind_name(FolderKind kind);

/// How deep below a collection folders are searched.
inline constexpr int kMaxDepth = 3;

struct Folder {
  std::filesystem::path path;
  FolderKind kind = FolderKind::kCollection;
  std::vector<Folder> children;  ///< In file-name order.
};

/// The kind of `dir` from its own files; nullopt if it is no output folder.
std::optional<FolderKind> recognize(const std::filesystem::path& dir);

/// `dir` and what lies below it; `skip` (the report's own files folder) is
/// not searched. Throws InputError naming `dir` and what was expected if
/// nothing in it is recognized.
Folder scan_folder(const std::filesystem::path& dir, const std::filesystem::path& skip = {});

}  // namespace bladesail::report
