// The --set text that gives one free gain its values, "controller.beta=[100, 25, 30]": what the
// tune file's bounds are checked with (tune_spec.cpp) and what every evaluation runs (tune.cpp),
// one spelling for both.
#pragma once

#include <string>
#include <vector>

#include "pera/common/number_text.hpp"
#include "pera/scenario/scenario_loader.hpp"

namespace pera::studies {

/// key=[v0, v1, ...], each number as common::format_number writes it.
inline scenario::Override gain_override(const std::string& key, const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + common::format_number(v[i]);
  return {key + "=" + s + "]"};
}

}  // namespace pera::studies
