// Errors in a study file (sweep, tune) the way the scenario loader words them: file:line:col of
// the YAML node, the key path, what is wrong (a ScenarioError); and the check both make that a
// file is one YAML document.
#pragma once

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <optional>
#include <sstream>
#include <string>

#include "pera/scenario/scenario_loader.hpp"

namespace pera::scenario {

/// "file:line:col" of the node, or the file alone when the node has no mark.
inline std::string yaml_location(const std::string& source, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return source;
  return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

[[noreturn]] inline void fail_at_node(const std::string& source, const YAML::Node& node,
                                      const std::string& key, const std::string& message) {
  throw ScenarioError(yaml_location(source, node), key, message);
}

namespace detail {

// The start of the second document of a YAML stream, if it has one (the other events ignored).
class DocumentStarts final : public YAML::EventHandler {
 public:
  YAML::Mark second;
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++count_ == 2) second = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  int count_ = 0;
};

}  // namespace detail

/// Where the second document of `text` starts, if it has one. YAML::Load reads the first
/// document and ignores the rest, so that the keys of a second one (two files concatenated) would
/// go unchecked: the stream's events say whether there is one. Not YAML::LoadAll: yaml-cpp 0.7
/// loops for ever, allocating, on some inputs (",#\xe7\xff", found by the loader's fuzz target);
/// here the parser runs twice at most. Throws YAML::ParserException as YAML::Load does.
inline std::optional<YAML::Mark> second_document(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  detail::DocumentStarts starts;
  if (parser.HandleNextDocument(starts) && parser.HandleNextDocument(starts)) return starts.second;
  return std::nullopt;
}

}  // namespace pera::scenario
