// The readers of the output and budget sections (spec_draft.hpp). output.snapshots holds the
// pictures' settings (picture_settings.hpp, docs/rendering.md), read here with their own ranges:
// they are the renderer's keys, outside the scenario schema.
#include "pera/common/number_text.hpp"
#include "spec_draft.hpp"

#include <tuple>

namespace pera::scenario::loader {

namespace {

std::vector<std::string> read_views(const YAML::Node& v, const std::string& path,
                                    const Context& ctx) {
  if (!v.IsSequence() || v.size() == 0) ctx.fail(path, v, "expected a list of views (3d, side)");
  std::vector<std::string> views;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const std::string view = read_word(v[i], p, ctx, {"3d", "side"});
    for (const auto& seen : views) {
      if (seen == view) ctx.fail(p, v[i], "view '" + view + "' listed twice");
    }
    views.push_back(view);
  }
  return views;
}

void read_camera_3d(const YAML::Node& node, const std::string& path, const Context& ctx,
                    Camera3dSpec& cam) {
  MapReader c(node, path, ctx);
  if (c.has("target")) cam.target = read_point(c.node()["target"], c.path("target"), ctx);
  if (c.has("azimuth_deg")) {
    cam.azimuth_deg =
        read_in_range(c.node()["azimuth_deg"], c.path("azimuth_deg"), ctx, -360.0, 360.0);
  }
  if (c.has("elevation_deg")) {
    // Not straight up or down: the picture's up direction (world z) would be undefined.
    cam.elevation_deg =
        read_in_range(c.node()["elevation_deg"], c.path("elevation_deg"), ctx, -85.0, 85.0);
  }
  if (c.has("distance"))
    cam.distance = read_positive(c.node()["distance"], c.path("distance"), ctx);
  if (c.has("fov_deg")) {
    cam.fov_deg = read_in_range(c.node()["fov_deg"], c.path("fov_deg"), ctx, 5.0, 120.0);
  }
  c.finish();
}

void read_camera_side(const YAML::Node& node, const std::string& path, const Context& ctx,
                      CameraSideSpec& cam) {
  MapReader c(node, path, ctx);
  if (c.has("target")) cam.target = read_point(c.node()["target"], c.path("target"), ctx);
  if (c.has("height")) cam.height = read_positive(c.node()["height"], c.path("height"), ctx);
  if (c.has("direction")) {
    cam.direction = read_point(c.node()["direction"], c.path("direction"), ctx);
    if (!(cam.direction->norm() > 0.0)) {
      ctx.fail(c.path("direction"), c.node()["direction"], "must not be the zero vector");
    }
  }
  c.finish();
}

// `output.snapshots: false` asks for none; a mapping says which. Times are checked against the
// duration in the validate stage.
SnapshotSpec read_snapshots(const YAML::Node& node, const std::string& path, const Context& ctx) {
  SnapshotSpec spec;
  if (node.IsScalar()) {
    if (read_bool(node, path, ctx)) return spec;
    spec.final = false;
    return spec;
  }
  MapReader m(node, path, ctx);
  if (m.has("times")) {
    const YAML::Node t = m.node()["times"];
    if (!t.IsSequence()) ctx.fail(m.path("times"), t, "expected a list of times in seconds");
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::string p = m.path("times") + "[" + std::to_string(i) + "]";
      spec.times.push_back(read_number(t[i], p, ctx));
    }
  }
  if (m.has("every")) {
    spec.every = read_positive(m.node()["every"], m.path("every"), ctx);
    // 10 ms apart at the closest: a finer series is a frame sequence (pera render --frames).
    if (spec.every < 0.01) ctx.fail(m.path("every"), m.node()["every"], "must be at least 0.01 s");
  }
  if (m.has("final")) spec.final = read_bool(m.node()["final"], m.path("final"), ctx);
  if (m.has("views")) spec.views = read_views(m.node()["views"], m.path("views"), ctx);
  auto size = [&](const char* key, int& value) {
    if (!m.has(key)) return;
    const YAML::Node n = m.node()[key];
    const long px = read_integer(n, m.path(key), ctx);
    if (px < 16 || px > 8192) ctx.fail(m.path(key), n, "must be in 16..8192 pixels");
    value = static_cast<int>(px);
  };
  size("width", spec.width);
  size("height", spec.height);
  if (m.has("camera_3d")) {
    read_camera_3d(m.node()["camera_3d"], m.path("camera_3d"), ctx, spec.camera_3d);
  }
  if (m.has("camera_side")) {
    read_camera_side(m.node()["camera_side"], m.path("camera_side"), ctx, spec.camera_side);
  }
  m.finish();
  return spec;
}

// output.columns (a list of the groups, each at most once) and output.lyapunov say the same of
// H_J: leaving it out is output.lyapunov: false. Both written and contradicting each other is
// an error rather than one silently winning.
void read_columns(MapReader& o, const Context& ctx, bool lyapunov_written, OutputSpec& out) {
  if (!o.has("columns")) {
    if (!out.lyapunov) out.columns = out.columns.without(sim::ColumnGroup::kHJ);
    return;
  }
  const YAML::Node node = o.node()["columns"];
  sim::ColumnGroups groups = sim::ColumnGroups::none();
  for (const std::string& word : read_key_words(node, "output.columns", ctx)) {
    groups = groups.with(*sim::column_group(word));
  }
  const bool hj = groups.has(sim::ColumnGroup::kHJ);
  if (lyapunov_written && out.lyapunov != hj) {
    ctx.fail("output.columns", node,
             hj ? "lists H_J, which output.lyapunov: false leaves out (drop one of the two)"
                : "leaves out H_J, which output.lyapunov: true asks for (drop one of the two)");
  }
  out.columns = groups;
  out.lyapunov = hj;
}

}  // namespace

void read_output(const YAML::Node& node, const Context& ctx, Draft& d) {
  MapReader o(node, "output", ctx);
  if (o.has("dir")) d.s.output.dir = read_text(o.node()["dir"], "output.dir", ctx, "a folder path");
  if (o.has("decimation")) {
    d.s.output.decimation =
        static_cast<int>(read_key_whole(o.node()["decimation"], "output.decimation", ctx));
  }
  if (o.has("snapshots")) {
    d.s.output.snapshots = read_snapshots(o.node()["snapshots"], "output.snapshots", ctx);
  }
  if (o.has("figures")) d.s.output.figures = read_bool(o.node()["figures"], "output.figures", ctx);
  const bool lyapunov_written = o.has("lyapunov");
  if (lyapunov_written) {
    d.s.output.lyapunov = read_bool(o.node()["lyapunov"], "output.lyapunov", ctx);
  }
  if (o.has("video")) d.s.output.video = read_bool(o.node()["video"], "output.video", ctx);
  if (o.has("format")) {
    d.s.output.format = read_kind<TrajectoryFormat>(o.node()["format"], "output.format", ctx);
  }
  read_columns(o, ctx, lyapunov_written, d.s.output);
  o.finish();
}

// budget.*: each limit positive (the schema's range), and at most its ceiling
// (scenario_loader.hpp).
void read_budget(const YAML::Node& node, const Context& ctx, BudgetSpec& budget) {
  MapReader b(node, "budget", ctx);
  const char* too_many = "beyond it the count does not fit the integers that hold it";
  const std::tuple<const char*, double*, double, const char*> limits[] = {
      {"max_ticks", &budget.max_ticks, kCeilingTicks, too_many},
      {"max_plant_steps_per_tick", &budget.max_plant_steps_per_tick, kCeilingPlantStepsPerTick,
       too_many},
      {"max_output_bytes", &budget.max_output_bytes, kCeilingOutputBytes, too_many},
      {"max_pictures", &budget.max_pictures, kCeilingPictures, too_many},
      {"max_path_samples", &budget.max_path_samples, kCeilingPathSamples,
       "the most a Cartesian path may have (1000 s of path at 2.5 ms)"},
      {"certificate_boxes", &budget.certificate_boxes, kCeilingCertificateBoxes, too_many}};
  for (const auto& [key, value, ceiling, why] : limits) {
    if (!b.has(key)) continue;
    const YAML::Node n = b.node()[key];
    *value = read_key_number(n, b.path(key), ctx);
    if (*value > ceiling) {
      ctx.fail(b.path(key), n,
               "at most " + format_short(ceiling) + " (not " + shown(n.Scalar()) + "): " + why);
    }
  }
  b.finish();
}

}  // namespace pera::scenario::loader
