// Run folders belong to pera: a foreign folder is refused untouched, a run replaces the previous
// run's files as a whole, files are written under unique names and never through a symlink, and
// the streamed trajectory has the bytes of the in-memory one.
#include "pera/io/run_folder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "pera/io/run_output.hpp"
#include "pera/io/trajectory_csv_writer.hpp"

#include "test_files.hpp"

namespace pera::tests {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return testing::scratch("run_folder", name); }
using testing::slurp;

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    out.insert(fs::relative(e.path(), dir).string());
  }
  return out;
}

TEST(RunFolder, AForeignFolderIsRefusedAndLeftAsItIs) {
  const fs::path dir = scratch("foreign");
  put(dir / "notes.txt", "mine");
  EXPECT_THROW(io::RunFolder::open_for_run(dir.string()), io::RunFolderError);
  EXPECT_EQ(entries(dir), std::set<std::string>{"notes.txt"});  // not even a lock file
  EXPECT_EQ(slurp(dir / "notes.txt"), "mine");
  EXPECT_THROW(io::RunFolder::open_for_run(""), io::RunFolderError);
  EXPECT_THROW(io::RunFolder::open_existing(dir.string()), io::RunFolderError);
  // A path under a file cannot be a folder.
  EXPECT_THROW(io::RunFolder::open_for_run((dir / "notes.txt" / "run").string()),
               io::RunFolderError);
}

// pera's own names planted as symlinks to a file outside: the lock file is opened O_NOFOLLOW (the
// folder cannot be used), a symlinked manifest is not a manifest (the folder is not pera's).
TEST(RunFolder, SymlinksAtPerasOwnNamesAreNotFollowed) {
  const fs::path dir = scratch("planted");
  const fs::path victim = dir.parent_path() / "planted_victim.txt";
  put(victim, "precious");
  io::RunFolder::open_for_run(dir.string());
  fs::remove(dir / io::kLockFile);
  fs::create_symlink(victim, dir / io::kLockFile);
  EXPECT_THROW(io::RunFolder::open_for_run(dir.string()), io::RunFolderError);
  fs::remove(dir / io::kLockFile);
  fs::rename(dir / io::kManifestFile, dir / "manifest.bak");
  fs::create_symlink(dir / "manifest.bak", dir / io::kManifestFile);
  EXPECT_THROW(io::RunFolder::open_for_run(dir.string()), io::RunFolderError);
  EXPECT_EQ(slurp(victim), "precious");
}

// A run folder whose snapshots/ (or frames/, figures/) became a symlink: pera run and pera render
// refuse it when they open the folder, before drawing, instead of writing PNGs through it.
TEST(RunFolder, ASymlinkedPictureSubfolderIsRefusedWhenOpened) {
  for (const std::string sub : {"snapshots", "frames", "figures"}) {
    const fs::path dir = scratch("linked_" + sub);
    const fs::path outside = scratch("outside_" + sub);
    fs::create_directories(outside);
    (void)io::RunFolder::open_for_run(dir.string());
    fs::create_directory_symlink(outside, dir / sub);
    EXPECT_THROW(io::RunFolder::open_for_run(dir.string()), io::RunFolderError) << sub;
    EXPECT_THROW(io::RunFolder::open_existing(dir.string()), io::RunFolderError) << sub;
    EXPECT_TRUE(fs::is_empty(outside));
  }
}

TEST(RunFolder, ANewOrEmptyFolderIsClaimedWithAnEmptyManifest) {
  const fs::path dir = scratch("fresh") / "nested";
  const io::RunFolder folder = io::RunFolder::open_for_run(dir.string());
  EXPECT_TRUE(folder.listed_files().empty());
  EXPECT_TRUE(fs::is_regular_file(dir / io::kManifestFile));
  // Claimed: a second run may use it.
  EXPECT_NO_THROW(io::RunFolder::open_for_run(dir.string()));
}

TEST(RunFolder, ACommitReplacesThePreviousFilesAsAWhole) {
  const fs::path dir = scratch("replace");
  io::RunFolder folder = io::RunFolder::open_for_run(dir.string());
  for (const char* f : {"a.txt", "snapshots/3d_t0001.000.png", "snapshots/3d_final.png",
                        "frames/frame_00000.png"}) {
    put(dir / f, "old");
  }
  put(dir / "snapshots/user_note.txt", "not listed: not pera's");
  folder.lock();
  folder.commit_manifest(
      {"a.txt", "snapshots/3d_t0001.000.png", "snapshots/3d_final.png", "frames/frame_00000.png"},
      [](const std::string&) { return true; });
  // The next set: only a.txt and one snapshot are written again.
  folder.commit_manifest({"a.txt", "snapshots/3d_final.png"},
                         [](const std::string&) { return true; });
  folder.unlock();
  EXPECT_EQ(folder.listed_files(), (std::vector<std::string>{"a.txt", "snapshots/3d_final.png"}));
  EXPECT_FALSE(fs::exists(dir / "snapshots/3d_t0001.000.png"));
  EXPECT_FALSE(fs::exists(dir / "frames"));  // emptied, so removed
  EXPECT_TRUE(fs::exists(dir / "snapshots/user_note.txt"));
  // A predicate keeps what it does not replace (pera render --frames keeps the snapshots).
  folder.lock();
  folder.commit_manifest({"frames/frame_00000.png"},
                         [](const std::string& f) { return f.rfind("frames/", 0) == 0; });
  folder.unlock();
  EXPECT_EQ(folder.listed_files(), (std::vector<std::string>{"a.txt", "frames/frame_00000.png",
                                                             "snapshots/3d_final.png"}));
}

TEST(RunFolder, AManifestCannotPointOutsideTheFolder) {
  for (const char* bad : {"  - ../outside.txt", "  - /etc/passwd", "  - a//b", "  - ./a"}) {
    EXPECT_THROW(io::parse_manifest(io::format_manifest({}) + bad + "\n", "m"), io::RunFolderError)
        << bad;
  }
  EXPECT_THROW(io::parse_manifest("files:\n  - a.txt\n", "m"),
               io::RunFolderError);  // no format line
  EXPECT_THROW(io::parse_manifest("format: 99\nfiles:\n", "m"), io::RunFolderError);
  EXPECT_EQ(io::parse_manifest(io::format_manifest({"a", "snapshots/b.png"}), "m"),
            (std::vector<std::string>{"a", "snapshots/b.png"}));
}

TEST(TempFile, ASymlinkAtTheTargetIsReplacedNotFollowed) {
  const fs::path dir = scratch("symlink");
  fs::create_directories(dir);
  put(dir / "victim.txt", "precious");
  fs::create_symlink(dir / "victim.txt", dir / "summary.yaml");
  // The name today's code used for its temporary file, planted too.
  fs::create_symlink(dir / "victim.txt", dir / "summary.yaml.tmp");
  common::write_file_atomically((dir / "summary.yaml").string(), "new");
  EXPECT_EQ(slurp(dir / "victim.txt"), "precious");
  EXPECT_FALSE(fs::is_symlink(dir / "summary.yaml"));
  EXPECT_EQ(slurp(dir / "summary.yaml"), "new");
}

TEST(TempFile, AnUncommittedFileLeavesNothingAndTheTargetIntact) {
  const fs::path dir = scratch("uncommitted");
  fs::create_directories(dir);
  put(dir / "trajectory.csv", "old");
  {
    common::TempFile a(dir / "trajectory.csv");
    common::TempFile b(dir / "trajectory.csv");  // a second writer gets its own name
    EXPECT_NE(a.temp_path(), b.temp_path());
    a.write("new", 3);
    EXPECT_EQ(entries(dir).size(), 3u);
  }
  EXPECT_EQ(entries(dir), std::set<std::string>{"trajectory.csv"});
  EXPECT_EQ(slurp(dir / "trajectory.csv"), "old");
}

// The streamed CSV is byte for byte the in-memory one, across several chunk flushes and with
// the values that stress the formatting (NaN, negative zero, denormals, long mantissas).
TEST(TrajectoryCsvWriter, StreamsTheBytesOfTheInMemoryTable) {
  const fs::path dir = scratch("stream");
  fs::create_directories(dir);
  const std::vector<std::string> columns{"t_s", "a", "b", "c"};
  sim::RecordedTable table(columns);
  io::TrajectoryCsvWriter writer(common::TempFile(dir / "trajectory.csv"), columns);
  const double specials[] = {std::nan(""), -0.0, 5e-324, 0.1, 1.0 / 3.0, -123456.789e-12};
  for (int k = 0; k < 40000; ++k) {  // about 1.5 MB: six chunks
    double* row = table.append_row();
    row[0] = k * 1e-3;
    row[1] = specials[k % 6];
    row[2] = std::sin(k * 0.37);
    row[3] = -k;
    EXPECT_TRUE(writer.add_row(row, columns.size()));
  }
  writer.finish().commit();
  EXPECT_TRUE(slurp(dir / "trajectory.csv") == io::format_trajectory_csv(table));
}

}  // namespace
}  // namespace pera::tests
