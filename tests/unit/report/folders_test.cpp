// Output folders are recognized by their files; a folder of folders is a
// collection down to kMaxDepth levels; anything else is refused by name.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "report/folders.hpp"
#include "support/scratch_dir.hpp"
#include "synthetic_folders.hpp"

namespace bladesail::report {
namespace {

namespace fs = std::filesystem;
using namespace testing;  // NOLINT: the synthetic folders, in a test file

class FoldersTest : public bladesail::testing::ScratchDirTest {};

TEST_F(FoldersTest, EachKindIsRecognizedByItsFiles) {
  make_run(dir_ / "run", "r");
  make_failed_run(dir_ / "failed", "f");
  make_shol(dir_ / "shol", "s");
  make_study(dir_ / "study", "st");
  make_study(dir_ / "pareto", "p", true);
  make_regress(dir_ / "regress", "g");
  EXPECT_EQ(recognize(dir_ / "run"), FolderKind::kRun);
  EXPECT_EQ(recognize(dir_ / "failed"), FolderKind::kRun);
  EXPECT_EQ(recognize(dir_ / "shol"), FolderKind::kShol);
  EXPECT_EQ(recognize(dir_ / "study"), FolderKind::kStudy);
  EXPECT_EQ(recognize(dir_ / "pareto"), FolderKind::kPareto);
  EXPECT_EQ(recognize(dir_ / "regress"), FolderKind::kRegress);
  EXPECT_EQ(recognize(dir_), std::nullopt);
}

TEST_F(FoldersTest, ACollectionHoldsItsFoldersInNameOrderDownToTheDepthLimit) {
  make_run(dir_ / "b_run", "r");
  make_shol(dir_ / "a" / "deep" / "shol", "s");
  make_run(dir_ / "c" / "1" / "2" / "3" / "too_deep", "r");
  make_run(dir_ / ".hidden", "r");
  make_run(dir_ / "b_run" / "inside_a_run", "r");  // a leaf is not searched
  const Folder f = scan_folder(dir_);
  EXPECT_EQ(f.kind, FolderKind::kCollection);
  ASSERT_EQ(f.children.size(), 2u);
  EXPECT_EQ(f.children[0].path.filename(), "a");
  EXPECT_EQ(f.children[0].kind, FolderKind::kCollection);
  ASSERT_EQ(f.children[0].children.size(), 1u);
  ASSERT_EQ(f.children[0].children[0].children.size(), 1u);
  EXPECT_EQ(f.children[0].children[0].children[0].kind, FolderKind::kShol);
  EXPECT_EQ(f.children[1].kind, FolderKind::kRun);
  EXPECT_TRUE(f.children[1].children.empty());
}

TEST_F(FoldersTest, ARegressionFolderHoldsItsStudies) {
  make_regress(dir_, "g");
  make_study(dir_ / "one", "one");
  // regress --out writes a study's outputs without its definition
  fs::remove(dir_ / "one" / "study_definition.json");
  const Folder f = scan_folder(dir_);
  EXPECT_EQ(f.kind, FolderKind::kRegress);
  ASSERT_EQ(f.children.size(), 1u);
  EXPECT_EQ(f.children[0].kind, FolderKind::kStudy);
}

TEST_F(FoldersTest, AFolderWithNothingRecognizedIsRefusedByName) {
  fs::create_directories(dir_ / "sub");
  write_text(dir_ / "sub" / "notes.txt", "x");
  try {
    (void)scan_folder(dir_);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(dir_.string()), std::string::npos) << m;
    EXPECT_NE(m.find("metrics.json (run)"), std::string::npos) << m;
    EXPECT_NE(m.find("regress.json (regress)"), std::string::npos) << m;
  }
  EXPECT_THROW((void)scan_folder(dir_ / "missing"), InputError);
}

}  // namespace
}  // namespace bladesail::report
