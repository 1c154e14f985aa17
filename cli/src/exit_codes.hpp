// The exit codes of the pera command, the one table of them (the help texts state them).
#pragma once

namespace pera::cli {

inline constexpr int kOk = 0;
inline constexpr int kBadInput = 1;   ///< invalid arguments, scenario or run folder
inline constexpr int kRunFailed = 2;  ///< the run (or the tuning) did not complete
inline constexpr int kOutputError = 3;
/// pera compare: the two runs differ (beyond the tolerance, or one stopped before the other).
inline constexpr int kRunsDiffer = 4;
/// 130 for SIGINT, 143 for SIGTERM, as shells report them.
inline constexpr int kSignalBase = 128;

}  // namespace pera::cli
