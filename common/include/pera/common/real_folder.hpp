// Folders pera writes into, held to one rule: a file pera writes lands inside the folder the user
// named, never through a symlink inside it. The folder itself may be a symlink (the user chose
// it); a subfolder pera makes (records/, plots/, snapshots/, figures/, before/ ...) must be a real
// folder. A subfolder that is a symlink is refused, not followed: it may point anywhere (a stale
// link, a shared folder), and writing through it would put a run's files outside its folder.
// The check is made when the subfolder is opened for writing; a folder swapped for a symlink
// while pera writes is an attack on the user's own files, out of what this guards against.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pera::common {

/// True if `p` itself is a regular file (lstat: a symlink to one is not).
bool is_regular_no_follow(const std::filesystem::path& p);

/// True if `p` itself is a folder (lstat: a symlink to one is not).
bool is_directory_no_follow(const std::filesystem::path& p);

/// The first of `names` that is present in `dir` but not a real folder (a symlink, a file), or
/// an empty string when each is absent or a real folder: what a folder's owner checks before it
/// writes into those subfolders.
std::string first_unreal_subfolder(const std::filesystem::path& dir,
                                   const std::vector<std::string>& names);

/// `dir / relative` as a real folder: each component of `relative` is made if missing and
/// refused if it is a symlink or not a folder. `relative` must stay inside `dir` (no `..`, not
/// absolute). Returns the path. Throws OutputError (atomic_file.hpp) naming the component.
std::filesystem::path real_subfolder(const std::filesystem::path& dir,
                                     const std::filesystem::path& relative);

}  // namespace pera::common
