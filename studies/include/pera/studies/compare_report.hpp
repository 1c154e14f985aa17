// What `pera compare` says and writes about two runs (run_comparison.hpp): the lines it prints,
// compare.yaml (deterministic: the same bytes for the same two run folders) and, with --out, the
// folder both go into with the figure of the two runs' errors and their difference
// (tools/plot_compare.py). docs/compare.md describes every figure.
#pragma once

#include <string>
#include <vector>

#include "pera/io/study_folder.hpp"
#include "pera/studies/run_comparison.hpp"

namespace pera::studies {

/// The figure's file, relative to the compare folder.
inline constexpr const char* kCompareFigure = "figures/compare_errors.png";

/// compare.yaml's text.
std::string format_compare_yaml(const ComparedRun& a, const ComparedRun& b, const RunComparison& c);

/// The report pera compare prints: the difference per joint, the verdict, then the two
/// summaries side by side (a figure equal in both on one line, else A's and B's).
std::vector<std::string> compare_report_lines(const ComparedRun& a, const ComparedRun& b,
                                              const RunComparison& c);

/// Claims `dir` for a comparison (io::StudyFolder, marker .pera-compare: new, empty or a
/// previous comparison's, whose outputs are replaced; figures/ must be a real folder). Throws
/// io::StudyFolderError.
io::StudyFolder claim_compare_folder(const std::string& dir, const ComparedRun& a,
                                     const ComparedRun& b);

/// Writes compare.yaml (atomically) into the claimed folder, then the figure; returns the lines
/// to print about them (the figure may be missing without matplotlib: the line says so).
/// Throws common::OutputError when compare.yaml cannot be written.
std::vector<std::string> write_compare_outputs(const io::StudyFolder& folder, const ComparedRun& a,
                                               const ComparedRun& b, const RunComparison& c);

}  // namespace pera::studies
