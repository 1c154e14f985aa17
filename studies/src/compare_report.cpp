#include "pera/studies/compare_report.hpp"

#include <filesystem>
#include <optional>

#include "pera/common/atomic_file.hpp"
#include "pera/common/number_text.hpp"
#include "pera/common/printable_text.hpp"
#include "pera/common/resource_paths.hpp"
#include "pera/io/run_figures.hpp"
#include "pera/io/run_summary.hpp"

namespace pera::studies {

namespace fs = std::filesystem;

namespace {

std::string optional_yaml(const std::optional<double>& x) {
  return x ? common::format_number(*x) : "null";
}

template <class F>
std::string per_joint(const RunComparison& c, F value) {
  std::string s = "[";
  for (std::size_t j = 0; j < c.joints.size(); ++j) s += (j ? ", " : "") + value(c.joints[j]);
  return s + "]";
}

std::string quoted_list(const std::vector<std::string>& words) {
  std::string s = "[";
  for (std::size_t i = 0; i < words.size(); ++i) s += (i ? ", " : "") + io::yaml_quoted(words[i]);
  return s + "]";
}

std::string pair_section(const std::string& header, const std::vector<FigurePair>& pairs) {
  std::string s = header;
  for (const FigurePair& p : pairs) s += "  " + p.key + ": [" + p.a + ", " + p.b + "]\n";
  return s;
}

std::string stop_yaml(const ComparedRun& r) {
  return r.stop_note.empty() ? "null" : io::yaml_quoted(r.stop_note);
}

}  // namespace

std::string format_compare_yaml(const ComparedRun& a, const ComparedRun& b,
                                const RunComparison& c) {
  std::string s =
      "# pera compare: two runs of one robot, joint by joint (angles in rad, times in s).\n";
  s += "run_a: " + io::yaml_quoted(a.dir) + "\n";
  s += "run_b: " + io::yaml_quoted(b.dir) + "\n";
  s += "robot: " + io::yaml_quoted(a.robot.name) + "\n";
  s += "joints: " + quoted_list(a.robot.joints) + "\n";
  s += "tolerance_rad: " + common::format_number(c.tolerance_rad) + "\n";
  s += std::string("agree: ") + (c.agree() ? "true" : "false") +
       "  # within the tolerance everywhere, and the same rows in both\n";
  s += "status: [" + a.status + ", " + b.status + "]\n";
  s += "stopped: [" + stop_yaml(a) + ", " + stop_yaml(b) + "]\n";
  s += "rows: [" + std::to_string(a.rows()) + ", " + std::to_string(b.rows()) + "]\n";
  s += "rows_compared: " + std::to_string(c.rows_compared) + "\n";
  s += "compared_from_s: " + common::format_number(c.from_s) + "\n";
  s += "compared_until_s: " + common::format_number(c.until_s) + "\n";
  s += "q_difference:  # |q_A - q_B| per joint over the compared rows\n";
  s += "  max_abs_rad: " +
       per_joint(c, [](const JointDifference& j) { return common::format_number(j.max_abs_rad); }) +
       "\n";
  s += "  max_at_s: " +
       per_joint(c, [](const JointDifference& j) { return optional_yaml(j.max_at_s); }) + "\n";
  s += "  first_exceeded_s: " +
       per_joint(c, [](const JointDifference& j) { return optional_yaml(j.first_exceeded_s); }) +
       "\n";
  s += pair_section("summary:  # each figure of summary.yaml: [A's, B's]\n",
                    side_by_side(a.summary, b.summary));
  s +=
      pair_section("timing:  # timing.yaml's loop figures, [A's, B's]: they vary from run to run\n",
                   side_by_side(a.timing, b.timing));
  return s;
}

namespace {

std::string readable_per_joint(const RunComparison& c,
                               std::optional<double> (*value)(const JointDifference&)) {
  std::string s = "[";
  for (std::size_t j = 0; j < c.joints.size(); ++j) {
    const std::optional<double> x = value(c.joints[j]);
    s += (j ? ", " : "") + (x ? common::format_readable(*x) : std::string("-"));
  }
  return s + "]";
}

std::string verdict(const ComparedRun& a, const ComparedRun& b, const RunComparison& c) {
  std::size_t worst = 0;
  for (std::size_t j = 1; j < c.joints.size(); ++j) {
    if (c.joints[j].max_abs_rad > c.joints[worst].max_abs_rad) worst = j;
  }
  const JointDifference& w = c.joints[worst];
  const std::string tol = common::format_readable(c.tolerance_rad) + " rad";
  std::string s;
  if (!c.same_length) {
    const ComparedRun& shorter = a.rows() < b.rows() ? a : b;
    s = std::string(&shorter == &a ? "A" : "B") + " stopped before the other (" +
        shorter.stop_note + "): compared up to t = " + common::format_number(c.until_s) + " s; ";
  }
  bool within = true;
  for (const JointDifference& j : c.joints) within = within && !j.first_exceeded_s;
  if (within) {
    s += "within " + tol + " (largest difference " + common::format_readable(w.max_abs_rad) +
         " rad)";
  } else {
    s += "beyond " + tol + ": " + common::format_readable(w.max_abs_rad) + " rad on joint " +
         std::to_string(worst + 1) + " (" + a.robot.joints[worst] +
         ") at t = " + common::format_number(*w.max_at_s) + " s";
  }
  return std::string(c.agree() ? "the runs agree: " : "the runs differ: ") + s;
}

void add_pairs(std::vector<std::string>& lines, const std::vector<FigurePair>& pairs) {
  for (const FigurePair& p : pairs) {
    if (p.a == p.b) {
      lines.push_back("  " + p.key + ": " + p.a + "  (both)");
    } else {
      lines.push_back("  " + p.key + ":");
      lines.push_back("    A " + p.a);
      lines.push_back("    B " + p.b);
    }
  }
}

}  // namespace

std::vector<std::string> compare_report_lines(const ComparedRun& a, const ComparedRun& b,
                                              const RunComparison& c) {
  std::vector<std::string> lines;
  lines.push_back("A: " + a.dir + " (" + (a.stop_note.empty() ? a.status : a.stop_note) + ")");
  lines.push_back("B: " + b.dir + " (" + (b.stop_note.empty() ? b.status : b.stop_note) + ")");
  lines.push_back("robot " + a.robot.text() + "; " + std::to_string(c.rows_compared) +
                  (c.rows_compared == 1 ? " row" : " rows") + " compared, t = " +
                  common::format_number(c.from_s) + ".." + common::format_number(c.until_s) + " s");
  lines.push_back(
      "max |q_A - q_B|:       " +
      readable_per_joint(
          c, [](const JointDifference& j) -> std::optional<double> { return j.max_abs_rad; }) +
      " rad");
  lines.push_back("  at t:                " +
                  readable_per_joint(c, [](const JointDifference& j) { return j.max_at_s; }) +
                  " s");
  lines.push_back(
      "first above tolerance: " +
      readable_per_joint(c, [](const JointDifference& j) { return j.first_exceeded_s; }) +
      " s (tolerance " + common::format_readable(c.tolerance_rad) + " rad)");
  lines.push_back(verdict(a, b, c));
  lines.push_back("summaries (summary.yaml), A and B:");
  add_pairs(lines, side_by_side(a.summary, b.summary));
  if (!a.timing.empty() || !b.timing.empty()) {
    lines.push_back("loop (timing.yaml: varies from run to run), A and B:");
    add_pairs(lines, side_by_side(a.timing, b.timing));
  }
  return lines;
}

io::StudyFolder claim_compare_folder(const std::string& dir, const ComparedRun& a,
                                     const ComparedRun& b) {
  // Any comparison's folder is taken: a comparison replaces the previous one's outputs.
  const std::string marker = "run_a: " + fs::absolute(a.dir).lexically_normal().string() +
                             "\nrun_b: " + fs::absolute(b.dir).lexically_normal().string() + "\n";
  return io::StudyFolder::claim(dir, "compare", marker,
                                [](const std::string&) { return std::string(); }, {"figures"});
}

std::vector<std::string> write_compare_outputs(const io::StudyFolder& folder, const ComparedRun& a,
                                               const ComparedRun& b, const RunComparison& c) {
  const fs::path& dir = folder.path();
  const std::string shown = common::without_control_characters(dir.string());
  common::write_file_atomically((dir / "compare.yaml").string(), format_compare_yaml(a, b, c));
  std::vector<std::string> lines{"compare.yaml in " + shown + "/"};
  // The previous comparison's figure must not stay beside this one's compare.yaml.
  const fs::path figure = folder.subfolder("figures") / fs::path(kCompareFigure).filename();
  std::error_code ec;
  fs::remove(figure, ec);
  const io::FiguresOutcome fig = io::run_plot_script(
      common::tools_dir() + "/plot_compare.py",
      {"--rows", std::to_string(c.rows_compared), "--tolerance",
       common::format_number(c.tolerance_rad), "--", dir.string(), a.dir, b.dir},
      "figure: " + shown + "/" + kCompareFigure);
  lines.push_back(fig.message);
  return lines;
}

}  // namespace pera::studies
