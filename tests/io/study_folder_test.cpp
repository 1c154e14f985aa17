// A study folder (io/study_folder.hpp) and real subfolders (common/real_folder.hpp): a user's
// folder is refused and left as it was, one study at a time holds a folder, and nothing is
// written through a symlinked subfolder.
#include "pera/io/study_folder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>

#include "pera/common/atomic_file.hpp"
#include "pera/common/real_folder.hpp"
#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;
using io::StudyFolder;

const StudyFolder::MarkerCheck kSameMarker = [](const std::string& have) {
  return have == "sweep_hash: 1\n" ? std::string() : std::string("another sweep");
};

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

TEST(StudyFolder, ANewFolderIsMadeAndMarked) {
  const fs::path dir = testing::scratch("study_folder", "new") / "deeper";
  {
    const StudyFolder f = StudyFolder::claim(dir.string(), "sweep", "sweep_hash: 1\n", kSameMarker);
    EXPECT_EQ(testing::slurp(dir / ".pera-sweep"), "sweep_hash: 1\n");
    EXPECT_TRUE(fs::is_directory(f.subfolder("records")));
  }
  // Claimed again by the same study once the first has let go: its own folder.
  EXPECT_NO_THROW(StudyFolder::claim(dir.string(), "sweep", "sweep_hash: 1\n", kSameMarker));
}

TEST(StudyFolder, AUsersFolderIsRefusedAndLeftAsItWas) {
  const fs::path dir = testing::scratch("study_folder", "users");
  fs::create_directories(dir);
  std::ofstream(dir / "history.csv") << "my data\n";
  try {
    StudyFolder::claim(dir.string(), "tune", "tune_file: t.yaml\n",
                       [](const std::string&) { return std::string(); });
    ADD_FAILURE() << "a folder of someone else's files was claimed";
  } catch (const io::StudyFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("not a tune folder (it holds history.csv)"),
              std::string::npos)
        << e.what();
  }
  // Not even the lock file was made.
  EXPECT_EQ(entries(dir), std::set<std::string>{"history.csv"});
  EXPECT_EQ(testing::slurp(dir / "history.csv"), "my data\n");
}

TEST(StudyFolder, AnotherStudysFolderIsRefused) {
  const fs::path dir = testing::scratch("study_folder", "other");
  (void)StudyFolder::claim(dir.string(), "sweep", "sweep_hash: 2\n",
                           [](const std::string&) { return std::string(); });
  // Another sweep (its marker differs) and another kind of study (a sweep folder for a tune).
  EXPECT_THROW(StudyFolder::claim(dir.string(), "sweep", "sweep_hash: 1\n", kSameMarker),
               io::StudyFolderError);
  EXPECT_THROW(StudyFolder::claim(dir.string(), "tune", "tune_file: t\n",
                                  [](const std::string&) { return std::string(); }),
               io::StudyFolderError);
  EXPECT_EQ(testing::slurp(dir / ".pera-sweep"), "sweep_hash: 2\n");
}

TEST(StudyFolder, ASecondClaimWhileTheFirstHoldsItIsRefused) {
  const fs::path dir = testing::scratch("study_folder", "held");
  std::optional<StudyFolder> first =
      StudyFolder::claim(dir.string(), "sweep", "sweep_hash: 1\n", kSameMarker);
  try {
    StudyFolder::claim(dir.string(), "sweep", "sweep_hash: 1\n", kSameMarker);
    ADD_FAILURE() << "two studies hold one folder";
  } catch (const io::StudyFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("another pera sweep is using it now"), std::string::npos)
        << e.what();
  }
  first.reset();  // released: the next one may go
  EXPECT_NO_THROW(StudyFolder::claim(dir.string(), "sweep", "sweep_hash: 1\n", kSameMarker));
}

TEST(StudyFolder, ASymlinkedOrFileSubfolderIsRefusedNotFollowed) {
  const fs::path dir = testing::scratch("study_folder", "links");
  const fs::path outside = testing::scratch("study_folder", "outside");
  fs::create_directories(outside);
  const StudyFolder f = StudyFolder::claim(dir.string(), "sweep", "sweep_hash: 1\n", kSameMarker);
  fs::create_directory_symlink(outside, dir / "records");
  EXPECT_THROW(f.subfolder("records"), common::OutputError);
  std::ofstream(dir / "plots") << "a file";
  EXPECT_THROW(f.subfolder("plots"), common::OutputError);
  // Nested: a real folder below a symlinked one is still refused at the link.
  fs::create_directory_symlink(outside, dir / "before");
  EXPECT_THROW(common::real_subfolder(dir, "before/snapshots"), common::OutputError);
  EXPECT_TRUE(fs::is_empty(outside)) << "something was written through a link";
  // Paths that leave the folder are not subfolders.
  EXPECT_THROW(common::real_subfolder(dir, "../x"), common::OutputError);
  EXPECT_THROW(common::real_subfolder(dir, "/tmp"), common::OutputError);
}

TEST(StudyFolder, TheFolderItselfMayBeASymlink) {
  // The user named it: a link as --out is their choice, unlike a link pera would write through.
  const fs::path real = testing::scratch("study_folder", "real_target");
  fs::create_directories(real);
  const fs::path link = testing::scratch("study_folder", "link_out");
  fs::create_directory_symlink(real, link);
  const StudyFolder f = StudyFolder::claim(link.string(), "sweep", "sweep_hash: 1\n", kSameMarker);
  EXPECT_TRUE(fs::is_directory(f.subfolder("records")));
  EXPECT_TRUE(fs::exists(real / ".pera-sweep"));
}

}  // namespace
}  // namespace pera::tests
