#include "yaml_reading.hpp"

#include "pera/common/number_text.hpp"
#include "pera/common/printable_text.hpp"
#include "pera/common/resource_paths.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace pera::scenario::loader {

std::string format_short(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string shown(const std::string& text) { return common::printable(text); }

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + shown(node.Scalar()) + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Null:
      return "nothing";
    default:
      return "an undefined value";
  }
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

void expect_in_schema(const std::string& path, std::initializer_list<ValueType> types) {
  for (const char* own : {"output.snapshots.", "plant.parameters.", "controller.parameters."}) {
    if (path.rfind(own, 0) == 0) return;
  }
  const ScenarioKey* key = find_scenario_key(path);
  if (key == nullptr) {
    throw std::logic_error("scenario loader: key '" + path + "' is not in the schema");
  }
  if (types.size() > 0 && std::find(types.begin(), types.end(), key->type) == types.end()) {
    throw std::logic_error("scenario loader: key '" + path + "' read as another type than the " +
                           "schema's " + type_name(key->type));
  }
}

double read_number(const YAML::Node& node, const std::string& path, const Context& ctx) {
  ctx.record(path, node);
  if (!node.IsScalar()) ctx.fail(path, node, "expected a number, got " + describe(node));
  const std::string& s = node.Scalar();
  double value = 0.0;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || first == last) {
    ctx.fail(path, node, "expected a number, got '" + shown(s) + "'");
  }
  if (!std::isfinite(value)) {
    ctx.fail(path, node, "expected a finite number, got '" + shown(s) + "'");
  }
  return value;
}

double read_positive(const YAML::Node& node, const std::string& path, const Context& ctx) {
  const double v = read_number(node, path, ctx);
  if (!(v > 0.0)) ctx.fail(path, node, "must be positive (not " + shown(node.Scalar()) + ")");
  return v;
}

long read_integer(const YAML::Node& node, const std::string& path, const Context& ctx) {
  ctx.record(path, node);
  if (!node.IsScalar()) ctx.fail(path, node, "expected a whole number, got " + describe(node));
  const std::string& s = node.Scalar();
  long value = 0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) {
    ctx.fail(path, node, "expected a whole number, got '" + shown(s) + "'");
  }
  return value;
}

std::string read_word(const YAML::Node& node, const std::string& path, const Context& ctx,
                      const std::vector<std::string>& choices) {
  ctx.record(path, node);
  if (!node.IsScalar()) ctx.fail(path, node, "expected a word, got " + describe(node));
  const std::string& s = node.Scalar();
  std::string list;
  for (const auto& c : choices) {
    if (c == s) return s;
    list += (list.empty() ? "" : ", ") + c;
  }
  ctx.fail(path, node, "unknown value '" + shown(s) + "' (expected one of: " + list + ")");
}

namespace {

enum class Sign { kAny, kPositive, kNonNegative };

Vector read_numbers(const YAML::Node& node, const std::string& path, const Context& ctx,
                    Sign sign = Sign::kAny) {
  ctx.record(path, node);
  if (!node.IsSequence()) {
    ctx.fail(path, node, "expected a list of numbers (one per joint), got " + describe(node));
  }
  std::size_t size = node.size();
  if (size > static_cast<std::size_t>(kMaxDof)) {
    if (!ctx.too_many_joints) {
      ctx.too_many_joints.emplace(ctx.where(path, node), path,
                                  "expected a list of at most " + std::to_string(kMaxDof) +
                                      " numbers (one per joint), got " + std::to_string(size));
    }
    size = static_cast<std::size_t>(kMaxDof);  // read on: the error above is raised later
  }
  Vector v(static_cast<Eigen::Index>(size));
  for (std::size_t i = 0; i < size; ++i) {
    const std::string p = path + "[" + std::to_string(i) + "]";
    const YAML::Node item = node[i];
    v(static_cast<Eigen::Index>(i)) = read_number(item, p, ctx);
    const double x = v(static_cast<Eigen::Index>(i));
    if (sign == Sign::kPositive && !(x > 0.0)) {
      ctx.fail(p, item, "must be positive (not " + shown(item.Scalar()) + ")");
    }
    if (sign == Sign::kNonNegative && !(x >= 0.0)) {
      ctx.fail(p, item, "must not be negative (not " + shown(item.Scalar()) + ")");
    }
  }
  return v;
}

// The schema's range of `path` (a list item's is its list's); any value outside the schema (the
// read_key_* functions are for its keys: expect_in_schema has let only those through).
const ValueRange& range_of(const std::string& path) {
  static const ValueRange kAnyValue;
  const ScenarioKey* key = find_scenario_key(path);
  return key != nullptr ? key->range : kAnyValue;
}

}  // namespace

namespace {

bool is_file(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::exists(p, ec) && !std::filesystem::is_directory(p, ec);
}

}  // namespace

std::string resolve_input_path(const std::string& written, const Context& ctx) {
  namespace fs = std::filesystem;
  const fs::path p(written);
  if (p.is_absolute()) return p.string();
  std::error_code ec;
  // Any file that is there, regular or not: the reader refuses what it cannot read, naming the
  // file that was meant (a FIFO next to the scenario is that FIFO, not "not found"). A folder
  // of that name does not stop the search (a file further up is meant); when nothing else is
  // found, the first folder is named (it is "not a regular file", not "cannot open").
  std::optional<fs::path> first_folder;
  auto found = [&](const fs::path& candidate) {
    if (is_file(candidate)) return true;
    if (!first_folder && fs::is_directory(candidate, ec)) first_folder = candidate;
    return false;
  };
  for (fs::path dir = fs::absolute(fs::path(ctx.source), ec).parent_path(); !dir.empty();
       dir = dir.parent_path()) {
    if (found(dir / p)) return (dir / p).lexically_normal().string();
    if (dir == dir.parent_path()) break;
  }
  if (found(p)) return fs::absolute(p, ec).lexically_normal().string();
  if (const fs::path data = fs::path(common::data_dir()) / p; found(data)) {
    return data.lexically_normal().string();
  }
  if (first_folder) return first_folder->lexically_normal().string();
  return fs::absolute(p, ec).lexically_normal().string();
}

bool read_bool(const YAML::Node& node, const std::string& path, const Context& ctx) {
  expect_in_schema(path, {ValueType::kBool, ValueType::kSnapshots});
  ctx.record(path, node);
  if (node.IsScalar()) {
    const std::string& s = node.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  ctx.fail(path, node, "expected true or false, got " + describe(node));
}

Eigen::Vector3d read_point(const YAML::Node& node, const std::string& path, const Context& ctx) {
  if (path.back() != ']') expect_in_schema(path, {ValueType::kPoint});  // not a list's item
  const Vector v = read_numbers(node, path, ctx);
  if (v.size() != 3) {
    ctx.fail(path, node,
             "expected a point [x, y, z] in metres, got " + std::to_string(v.size()) + " numbers");
  }
  return Eigen::Vector3d(v(0), v(1), v(2));
}

double read_in_range(const YAML::Node& node, const std::string& path, const Context& ctx,
                     double low, double high) {
  const double v = read_number(node, path, ctx);
  if (!(v >= low && v <= high)) {
    ctx.fail(path, node,
             "must be in [" + common::format_number(low) + ", " + common::format_number(high) +
                 "] (not " + shown(node.Scalar()) + ")");
  }
  return v;
}

std::string read_text(const YAML::Node& node, const std::string& path, const Context& ctx,
                      const char* what) {
  expect_in_schema(path, {ValueType::kText, ValueType::kPath});
  ctx.record(path, node);
  if (!node.IsScalar() || node.Scalar().empty())
    ctx.fail(path, node, std::string("expected ") + what);
  return node.Scalar();
}

std::vector<Vector> read_vector_list(const YAML::Node& node, const std::string& path,
                                     const Context& ctx) {
  expect_in_schema(path, {ValueType::kJointVectors, ValueType::kJointVectorOrList});
  ctx.record(path, node);
  if (!node.IsSequence() || node.size() == 0) {
    ctx.fail(
        path, node,
        "expected a list of joint vectors (one list of numbers per time), got " + describe(node));
  }
  std::vector<Vector> rows;
  for (std::size_t i = 0; i < node.size(); ++i) {
    rows.push_back(read_numbers(node[i], path + "[" + std::to_string(i) + "]", ctx));
  }
  return rows;
}

double read_key_number(const YAML::Node& node, const std::string& path, const Context& ctx,
                       const char* hint) {
  expect_in_schema(path, {ValueType::kNumber});
  const double v = read_number(node, path, ctx);
  const ValueRange& r = range_of(path);
  const std::string why =
      hint != nullptr ? std::string(" (") + hint + ")" : " (not " + shown(node.Scalar()) + ")";
  switch (r.kind) {
    case ValueRange::Kind::kAny:
      break;
    case ValueRange::Kind::kPositive:
      if (!(v > 0.0)) ctx.fail(path, node, "must be positive" + why);
      break;
    case ValueRange::Kind::kNonNegative:
      if (!(v >= 0.0)) ctx.fail(path, node, "must not be negative" + why);
      break;
    case ValueRange::Kind::kClosed:
      if (!(v >= r.low && v <= r.high)) {
        ctx.fail(path, node,
                 "must be in [" + common::format_number(r.low) + ", " +
                     common::format_number(r.high) + "]" + why);
      }
      break;
  }
  return v;
}

long read_key_whole(const YAML::Node& node, const std::string& path, const Context& ctx) {
  expect_in_schema(path, {ValueType::kWholeNumber});
  const long v = read_integer(node, path, ctx);
  const ValueRange& r = range_of(path);
  const double x = static_cast<double>(v);
  switch (r.kind) {
    case ValueRange::Kind::kAny:
      break;
    case ValueRange::Kind::kPositive:
      if (v < 1) ctx.fail(path, node, "must be at least 1");
      break;
    case ValueRange::Kind::kNonNegative:
      if (v < 0) ctx.fail(path, node, "must not be negative");
      break;
    case ValueRange::Kind::kClosed:
      if (!(x >= r.low && x <= r.high)) {
        ctx.fail(path, node, "must be in " + range_text(*find_scenario_key(path)));
      }
      break;
  }
  return v;
}

Vector read_key_numbers(const YAML::Node& node, const std::string& path, const Context& ctx) {
  expect_in_schema(path, {ValueType::kJointVector, ValueType::kJointVectorOrList});
  switch (range_of(path).kind) {
    case ValueRange::Kind::kPositive:
      return read_numbers(node, path, ctx, Sign::kPositive);
    case ValueRange::Kind::kNonNegative:
      return read_numbers(node, path, ctx, Sign::kNonNegative);
    default:
      return read_numbers(node, path, ctx, Sign::kAny);
  }
}

namespace {

// The schema's words of a word key ("rk4, euler" -> {"rk4", "euler"}).
std::vector<std::string> schema_words(const std::string& path) {
  std::vector<std::string> choices;
  const std::string& all = find_scenario_key(path)->choices;
  for (std::size_t a = 0; a < all.size();) {
    std::size_t b = all.find(", ", a);
    if (b == std::string::npos) b = all.size();
    choices.push_back(all.substr(a, b - a));
    a = b + 2;
  }
  return choices;
}

}  // namespace

std::string read_key_word(const YAML::Node& node, const std::string& path, const Context& ctx) {
  expect_in_schema(path, {ValueType::kWord});
  return read_word(node, path, ctx, schema_words(path));
}

std::vector<std::string> read_key_words(const YAML::Node& node, const std::string& path,
                                        const Context& ctx) {
  expect_in_schema(path, {ValueType::kWords});
  ctx.record(path, node);
  const std::vector<std::string> choices = schema_words(path);
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  if (!node.IsSequence() || node.size() == 0) {
    ctx.fail(path, node,
             "expected a list of at least one of " + list + " (each at most once), got " +
                 (node.IsSequence() ? std::string("an empty list") : describe(node)));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    std::string w = read_word(node[i], item, ctx, choices);
    if (std::find(out.begin(), out.end(), w) != out.end()) {
      ctx.fail(item, node[i], "'" + shown(w) + "' is named twice (each at most once)");
    }
    out.push_back(std::move(w));
  }
  return out;
}

}  // namespace pera::scenario::loader
