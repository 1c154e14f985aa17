#include "pera/io/run_folder_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "pera/common/bounded_file.hpp"
#include "pera/io/run_folder.hpp"
#include "pera/io/run_summary.hpp"
#include "pera/io/trajectory_npy.hpp"

namespace pera::io {

namespace fs = std::filesystem;

namespace {

// summary.yaml and timing.yaml are a few kilobytes; a larger file is not pera's.
constexpr std::size_t kMaxFigureFileBytes = std::size_t{1} << 20;

// A value as YAML text: a quoted scalar stays quoted (yaml-cpp tags it "!"), a list is a flow
// list of its entries.
std::string yaml_text(const YAML::Node& node) {
  if (node.IsNull()) return "null";
  if (node.IsScalar()) {
    return node.Tag() == "!" ? yaml_quoted(node.Scalar()) : node.Scalar();
  }
  if (node.IsSequence()) {
    std::string s = "[";
    for (std::size_t i = 0; i < node.size(); ++i) s += (i ? ", " : "") + yaml_text(node[i]);
    return s + "]";
  }
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

void flatten_into(const YAML::Node& map, const std::string& prefix, std::vector<YamlFigure>& out) {
  for (const auto& kv : map) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      flatten_into(kv.second, key + ".", out);
    } else {
      out.push_back({key, yaml_text(kv.second)});
    }
  }
}

// A figure's YAML text as a node (a figure's text is what yaml_text made of a node).
YAML::Node node_of(const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception&) {
    return YAML::Node();
  }
}

std::optional<double> number_of(const YAML::Node& node) {
  if (!node.IsScalar() || node.Tag() == "!") return std::nullopt;
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::vector<YamlFigure> read_yaml_figures(const std::string& path) {
  std::string text;
  const common::BoundedRead r = common::read_bounded_file(path, kMaxFigureFileBytes, text);
  if (r == common::BoundedRead::kCannotOpen) {
    throw std::runtime_error(path + ": cannot be read (is it a pera run folder?)");
  }
  if (r != common::BoundedRead::kOk) {
    throw std::runtime_error(path + ": not a regular file of at most 1 MiB");
  }
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) + ": not pera's YAML (" +
                             e.msg + ")");
  }
  if (!root.IsMap()) throw std::runtime_error(path + ": not a mapping of figures");
  std::vector<YamlFigure> figures;
  flatten_into(root, "", figures);
  return figures;
}

const YamlFigure* find_figure(const std::vector<YamlFigure>& figures, const std::string& key) {
  for (const YamlFigure& f : figures) {
    if (f.key == key) return &f;
  }
  return nullptr;
}

std::optional<double> FinishedRun::number(const std::string& key) const {
  // "path[i]": the i-th entry (from 0) of the list at path.
  const std::size_t open = key.find('[');
  if (open != std::string::npos && key.back() == ']') {
    const std::string index = key.substr(open + 1, key.size() - open - 2);
    if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos) {
      return std::nullopt;
    }
    const YamlFigure* f = find_figure(summary, key.substr(0, open));
    if (f == nullptr) return std::nullopt;
    const YAML::Node list = node_of(f->text);
    const std::size_t i = std::stoul(index);
    if (!list.IsSequence() || i >= list.size()) return std::nullopt;
    return number_of(list[i]);
  }
  const YamlFigure* f = find_figure(summary, key);
  return f ? number_of(node_of(f->text)) : std::nullopt;
}

std::vector<double> FinishedRun::numbers(const std::string& key) const {
  const YamlFigure* f = find_figure(summary, key);
  if (f == nullptr) return {};
  const YAML::Node list = node_of(f->text);
  if (!list.IsSequence()) return {};
  std::vector<double> out;
  for (std::size_t i = 0; i < list.size(); ++i) out.push_back(number_of(list[i]).value_or(NAN));
  return out;
}

FinishedRun read_run_folder(const std::string& dir) {
  (void)RunFolder::open_existing(dir);  // reads the manifest; writes nothing
  FinishedRun run;
  run.dir = dir;
  const fs::path d(dir);
  run.summary = read_yaml_figures((d / "summary.yaml").string());
  const YamlFigure* status = find_figure(run.summary, "status");
  if (status == nullptr) throw std::runtime_error((d / "summary.yaml").string() + ": no status");
  run.status = status->text;
  if (const YamlFigure* names = find_figure(run.summary, "joint_names")) {
    const YAML::Node list = node_of(names->text);
    for (std::size_t i = 0; list.IsSequence() && i < list.size(); ++i) {
      run.joint_names.push_back(list[i].IsScalar() ? list[i].Scalar() : std::string());
    }
  }
  std::error_code ec;
  const fs::path npy = d / "trajectory.npy", csv = d / "trajectory.csv";
  if (fs::exists(npy, ec)) {
    run.trajectory_file = npy.string();
  } else if (fs::exists(csv, ec)) {
    run.trajectory_file = csv.string();
  } else {
    throw std::runtime_error(dir + ": no trajectory.csv or trajectory.npy");
  }
  run.trajectory = read_trajectory_file(run.trajectory_file);
  return run;
}

}  // namespace pera::io
