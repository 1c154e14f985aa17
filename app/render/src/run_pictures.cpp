#include "pera/render/run_pictures.hpp"

#include <cstdio>
#include <exception>

#include "pera/app/run_figures.hpp"
#include "pera/render/run_rendering.hpp"

namespace pera::render {

RunPicturesReport make_run_pictures(const std::string& run_dir, const app::Scenario& scenario,
                                    const app::RecordedTable& table) {
  RunPicturesReport report;
  if (table.rows() > 0) {
    const double end = table.at(table.rows() - 1, table.column_index("t_s"));
    const auto requests = snapshot_requests(scenario.snapshots, end);
    if (!requests.empty()) {
      try {
        const RenderTiming t = render_snapshots(run_dir, scenario, table, requests);
        char line[160];
        std::snprintf(line, sizeof line, "%d snapshots in %s/snapshots/ (%.0f ms each)", t.pictures,
                      run_dir.c_str(), 1e3 * t.wall_s / t.pictures);
        report.lines.emplace_back(line);
      } catch (const std::exception& e) {
        report.lines.push_back(std::string("no snapshots: ") + e.what());
        report.failed = true;
      }
    }
  }
  if (scenario.figures) report.lines.push_back(app::make_run_figures(run_dir).message);
  return report;
}

}  // namespace pera::render
