#include "pera/app/run_pictures.hpp"

#include <cstdio>
#include <exception>

#include "pera/app/picture_choices.hpp"
#include "pera/app/renderer_loader.hpp"
#include "pera/app/run_figures.hpp"

namespace pera::app {

RunPicturesReport make_run_pictures(const std::string& run_dir, const Scenario& scenario,
                                    const RecordedTable& table) {
  RunPicturesReport report;
  if (table.rows() > 0) {
    const double end = table.at(table.rows() - 1, table.column_index("t_s"));
    const auto requests = render::snapshot_requests(scenario.snapshots, end);
    if (!requests.empty()) {
      try {
        const render::RenderOutcome out = renderer().render_snapshots(
            run_to_draw(scenario, run_dir), table, *robot_to_draw(scenario), requests);
        if (!out.error.empty()) {
          report.lines.push_back("no snapshots: " + out.error);
          report.failed = true;
        } else {
          char line[160];
          std::snprintf(line, sizeof line, "%d snapshots in %s/snapshots/ (%.0f ms each)",
                        out.timing.pictures, run_dir.c_str(),
                        1e3 * out.timing.wall_s / out.timing.pictures);
          report.lines.emplace_back(line);
        }
      } catch (const std::exception& e) {
        report.lines.push_back(std::string("no snapshots: ") + e.what());
        report.failed = true;
      }
    }
  }
  if (scenario.figures) report.lines.push_back(make_run_figures(run_dir).message);
  return report;
}

}  // namespace pera::app
