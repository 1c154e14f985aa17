// A finished run folder read back (pera::io): the joints it names, its recorded rows, and the
// largest |e| after the settle time computed from trajectory.csv / trajectory.npy beside the
// figure summary.yaml gives for it.
//
//   read_run RUN_FOLDER
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "pera/io/run_folder_reader.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: read_run RUN_FOLDER\n");
    return 1;
  }
  try {
    const pera::io::FinishedRun run = pera::io::read_run_folder(argv[1]);
    std::printf("status: %s\njoints:", run.status.c_str());
    for (const std::string& name : run.joint_names) std::printf(" %s", name.c_str());
    std::printf("\nrows: %zu (%s)\n", run.trajectory.rows(), run.trajectory_file.c_str());
    // trajectory.csv numbers joints from 1 (e1_rad, ...), the summary's lists from 0.
    const double settle = run.number("settle_time_s").value_or(0.0);
    const std::size_t t_col = run.trajectory.column_index("t_s");
    double from_rows = 0.0;
    for (std::size_t j = 0; j < run.joint_names.size(); ++j) {
      std::string e = "e";  // built with += (GCC 12 warns falsely on "e" + std::string chains)
      e += std::to_string(j + 1);
      e += "_rad";
      const std::size_t e_col = run.trajectory.column_index(e);
      for (std::size_t r = 0; r < run.trajectory.rows(); ++r) {
        if (run.trajectory.at(r, t_col) >= settle) {
          from_rows = std::max(from_rows, std::abs(run.trajectory.at(r, e_col)));
        }
      }
    }
    double from_summary = 0.0;
    for (const double e : run.numbers("tracking_error.max_abs_after_settle_rad")) {
      from_summary = std::max(from_summary, e);
    }
    std::printf("max_error_after_settle_rad: %.17g (rows) %.17g (summary)\n", from_rows,
                from_summary);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
