// The dependency rule of the layers (README.md, "Layout"): every source and header under a layer's
// folder includes pera/ headers only of the layers that folder may depend on. It reads the files
// of the source tree (PERA_SOURCE_DIR), so it needs no target of the layers themselves, and it
// fails on the line that breaks the rule, with the file and the line number.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The one table of the rule: a folder of the source tree (relative to the root) and the pera/
// include prefixes its files may use (pera/<prefix>/...). A file takes the rule of the longest
// folder it is in. nullopt: anything (the programs and the tests put the layers together).
//
// Why: a robot's control computer links control + planning (+ model, common) only, so they may
// not reach for the branch and bound or the gain search (analysis), nor for the simulated physics
// (plant); and the plant and the control law never include each other, so that the controller
// runs on the real arm unchanged and the simulated arm knows nothing of the law it is driven by.
// Each layer builds on those before it only: common <- model (urdf) <- planning <- control <-
// analysis, and plant on model and urdf. sim (the closed loop) is the one place where a plant
// meets a controller: it builds on plant, control and planning, never on analysis (it computes
// no certificate) nor on a scenario (no spec, no YAML). scenario (the spec, its loader, the
// Setup) builds on sim and analysis; it owns the plain data of which pictures a run asks for,
// so that the renderer reads it from below and the scenario never includes the renderer. io (a
// run's files: the run folder, the CSV and YAML outputs, the figures) builds on the scenario,
// render (the renderer module and the pictures of a run) and studies (sweeps, tuning) on io,
// neither on the other.
// pera_model itself is below its URDF reader
// (pera_urdf links pera_model), so model/ without model/urdf/ may not include pera/urdf.
struct LayerRule {
  std::string folder;
  std::optional<std::set<std::string>> allowed;
};

const std::vector<LayerRule>& layer_rules() {
  static const std::vector<LayerRule> rules = {
      {"common", std::set<std::string>{"common"}},
      {"model", std::set<std::string>{"common", "model"}},
      {"model/urdf", std::set<std::string>{"common", "model", "urdf"}},
      {"planning", std::set<std::string>{"common", "model", "planning"}},
      {"control", std::set<std::string>{"common", "model", "planning", "control"}},
      {"analysis", std::set<std::string>{"common", "model", "planning", "control", "analysis"}},
      {"plant", std::set<std::string>{"common", "model", "urdf", "plant"}},
      {"sim", std::set<std::string>{"common", "model", "planning", "control", "plant", "sim"}},
      {"scenario", std::set<std::string>{"common", "model", "urdf", "planning", "control",
                                         "analysis", "plant", "sim", "scenario"}},
      {"io", std::set<std::string>{"common", "model", "urdf", "planning", "control", "analysis",
                                   "plant", "sim", "scenario", "io"}},
      {"render", std::set<std::string>{"common", "model", "urdf", "planning", "control", "analysis",
                                       "plant", "sim", "scenario", "io", "render"}},
      {"studies", std::set<std::string>{"common", "model", "urdf", "planning", "control",
                                        "analysis", "plant", "sim", "scenario", "io", "studies"}},
      {"cli", std::nullopt},
      // Programs outside the bench (docs/cpp_api.md): the installed layers only.
      {"examples", std::set<std::string>{"common", "model", "urdf", "planning", "control",
                                         "analysis", "plant", "sim", "scenario", "io"}},
      {"python", std::nullopt},
      {"tests", std::nullopt},
  };
  return rules;
}

bool is_source(const fs::path& p) {
  static const std::set<std::string> kExtensions = {".cpp", ".hpp", ".h",   ".cc",
                                                    ".cxx", ".hh",  ".ipp", ".inl"};
  return kExtensions.count(p.extension().string()) > 0;
}

// The rule of a file given by its path relative to the root (generic form, '/'): the longest
// folder of the table that holds it; nullptr when none does.
const LayerRule* rule_for(const std::string& relative) {
  const LayerRule* best = nullptr;
  for (const LayerRule& r : layer_rules()) {
    if (relative.rfind(r.folder + "/", 0) == 0 &&
        (best == nullptr || r.folder.size() > best->folder.size())) {
      best = &r;
    }
  }
  return best;
}

// The layer a line includes from, "" for a line that includes no pera/<layer>/ header: the
// line read as `\s*#\s*include\s*[<"]pera/<layer>/` by hand (std::regex draws a false
// -Wmaybe-uninitialized from GCC 12 in the sanitizer build, where warnings are errors).
std::string included_layer(const std::string& line) {
  std::size_t i = 0;
  auto blanks = [&] {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  };
  auto word = [&](const char* w) {
    const std::size_t n = std::char_traits<char>::length(w);
    if (line.compare(i, n, w) != 0) return false;
    i += n;
    return true;
  };
  blanks();
  if (!word("#")) return "";
  blanks();
  if (!word("include")) return "";
  blanks();
  if (i >= line.size() || (line[i] != '"' && line[i] != '<')) return "";
  ++i;
  if (!word("pera/")) return "";
  const std::size_t start = i;
  while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || line[i] == '_')) {
    ++i;
  }
  if (i == start || i >= line.size() || line[i] != '/') return "";
  return line.substr(start, i - start);
}

// The include lines of `text` that `rule` does not allow, as "line N: <the line>".
std::vector<std::string> violations(const LayerRule& rule, const std::string& text) {
  std::vector<std::string> found;
  if (!rule.allowed) return found;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string layer = included_layer(line);
    if (!layer.empty() && rule.allowed->count(layer) == 0) {
      found.push_back("line " + std::to_string(number) + ": " + line);
    }
  }
  return found;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The C++ files of the source tree, relative to the root: hidden folders and build trees (any
// folder with a CMakeCache.txt, e.g. build/ inside the tree) left out.
std::vector<std::string> source_files() {
  const fs::path root = PERA_SOURCE_DIR;
  std::vector<std::string> files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::path& p = it->path();
    if (it->is_directory()) {
      if (p.filename().string().rfind('.', 0) == 0 || fs::exists(p / "CMakeCache.txt")) {
        it.disable_recursion_pending();
      }
      continue;
    }
    if (it->is_regular_file() && is_source(p)) {
      files.push_back(fs::relative(p, root).generic_string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

LayerRule rule_named(const std::string& folder) {
  for (const LayerRule& r : layer_rules()) {
    if (r.folder == folder) return r;
  }
  ADD_FAILURE() << "no rule for " << folder;
  return {folder, std::set<std::string>{}};
}

TEST(DependencyRule, EveryLayerIncludesOnlyTheLayersItMayDependOn) {
  std::map<std::string, int> checked;  // files per rule folder
  std::ostringstream broken;
  for (const std::string& f : source_files()) {
    const LayerRule* rule = rule_for(f);
    if (rule == nullptr) continue;  // the test below fails for it
    ++checked[rule->folder];
    for (const std::string& v : violations(*rule, slurp(fs::path(PERA_SOURCE_DIR) / f))) {
      broken << "  " << f << " " << v << "\n";
    }
  }
  EXPECT_TRUE(broken.str().empty()) << "includes of a layer the folder may not depend on:\n"
                                    << broken.str();
  // Not vacuous: every folder of the table held files that were read.
  for (const LayerRule& r : layer_rules()) {
    EXPECT_GT(checked[r.folder], 0) << "no source read under " << r.folder << "/";
  }
}

TEST(DependencyRule, EveryFolderWithSourcesIsInTheTable) {
  std::set<std::string> outside;
  for (const std::string& f : source_files()) {
    if (rule_for(f) == nullptr) outside.insert(f.substr(0, f.find('/')));
  }
  std::string names;
  for (const std::string& s : outside) names += " " + s;
  EXPECT_TRUE(outside.empty()) << "folders with C++ sources that are in no layer of the table "
                                  "(add them to layer_rules()):"
                               << names;
}

// The checker itself catches a violation: a synthetic include of a layer above (or beside) each
// restricted folder is flagged, in each spelling of an include line, and an allowed one is not.
TEST(DependencyRule, TheCheckerFlagsAnIncludeOfAHigherLayer) {
  struct Case {
    std::string folder, line;
    bool flagged;
  };
  const std::vector<Case> cases = {
      {"common", "#include \"pera/model/types.hpp\"", true},
      {"model", "#include \"pera/planning/trajectory.hpp\"", true},
      {"model", "#include \"pera/urdf/robot_description.hpp\"", true},
      {"model/urdf", "#include \"pera/urdf/robot_description.hpp\"", false},
      {"model/urdf", "#include \"pera/plant/model_plant.hpp\"", true},
      {"planning", "#include \"pera/control/controller.hpp\"", true},
      {"planning", "#include \"pera/model/tool_kinematics.hpp\"", false},
      {"control", "#include \"pera/analysis/torque_certificate.hpp\"", true},
      {"control", "  #  include <pera/analysis/starting_gains.hpp>", true},
      {"control", "#include \"pera/plant/model_plant.hpp\"", true},
      {"control", "#include \"pera/planning/trajectory.hpp\"", false},
      {"control", "// #include \"pera/analysis/torque_certificate.hpp\" (a comment)", false},
      {"analysis", "#include \"pera/app/scenario.hpp\"", true},
      {"analysis", "#include \"pera/control/passivity_controller.hpp\"", false},
      {"plant", "#include \"pera/control/controller.hpp\"", true},
      {"plant", "#include <pera/planning/trajectory.hpp>", true},
      {"plant", "#include \"pera/analysis/joint_region.hpp\"", true},
      {"plant", "#include \"pera/urdf/robot_meshes.hpp\"", false},
      {"cli", "#include \"pera/analysis/torque_certificate.hpp\"", false},
  };
  for (const Case& c : cases) {
    const std::string text = "#include <vector>\n" + c.line + "\nint x;\n";
    const std::vector<std::string> v = violations(rule_named(c.folder), text);
    EXPECT_EQ(v.size(), c.flagged ? 1u : 0u) << c.folder << ": " << c.line;
    if (c.flagged && v.size() == 1) {
      EXPECT_EQ(v[0], "line 2: " + c.line);
    }
  }
  // A file is checked by the rule of the longest folder that holds it.
  ASSERT_NE(rule_for("model/urdf/src/robot_description.cpp"), nullptr);
  EXPECT_EQ(rule_for("model/urdf/src/robot_description.cpp")->folder, "model/urdf");
  EXPECT_EQ(rule_for("model/src/types.cpp")->folder, "model");
  EXPECT_EQ(rule_for("controlx/a.cpp"), nullptr);
}

}  // namespace
