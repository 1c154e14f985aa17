#include "pera/cli/key_listing.hpp"

#include "pera/scenario/scenario_schema.hpp"

namespace pera::cli {

namespace {

bool under(const std::string& path, const std::string& prefix) {
  if (prefix.empty() || path == prefix) return true;
  return path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
         path[prefix.size()] == '.';
}

// "numbers, one per joint, > 0 [N m]; one of: ..." : what the value is.
std::string value_text(const scenario::ScenarioKey& k) {
  std::string out = scenario::type_name(k.type);
  const std::string range = scenario::range_text(k);
  if (!range.empty()) {
    out += ", ";
    out += range;
  }
  if (!k.unit.empty()) {
    out += " [";
    out += k.unit;
    out += "]";
  }
  if (!k.choices.empty()) {
    out += ": ";
    out += k.choices;
  }
  return out;
}

}  // namespace

std::string scenario_key_listing(const std::string& prefix) {
  std::string out;
  for (const scenario::ScenarioKey& k : scenario::scenario_keys()) {
    if (!under(k.path, prefix)) continue;
    const std::string& default_text = k.default_note.empty() ? k.default_value : k.default_note;
    out += k.path;
    out += "  (";
    out += value_text(k);
    out += ")";
    if (!default_text.empty()) {
      out += "  default: ";
      out += default_text;
    }
    out += "\n    ";
    out += k.help;
    out += "\n";
  }
  return out;
}

}  // namespace pera::cli
