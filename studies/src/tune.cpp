#include "pera/studies/tune.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>
#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <thread>

#include "gain_override.hpp"
#include "pera/common/atomic_file.hpp"
#include "pera/common/number_text.hpp"
#include "pera/common/printable_text.hpp"
#include "pera/common/resource_paths.hpp"
#include "pera/io/run_figures.hpp"
#include "pera/io/run_output.hpp"
#include "pera/scenario/run_setup.hpp"
#include "pera/scenario/scenario_setup.hpp"
#include "pera/studies/sweep.hpp"

namespace pera::studies {
namespace {

namespace fs = std::filesystem;

// What an evaluation scores when a run fails: worse than any error a run that completes has.
constexpr double kFailedObjective = 1e3;

std::vector<scenario::Override> gain_overrides(const TuneSpec& spec,
                                               const std::vector<std::vector<double>>& gains) {
  std::vector<scenario::Override> set;
  for (std::size_t k = 0; k < spec.free.size(); ++k) {
    set.push_back(gain_override(spec.free[k].key, gains[k]));
  }
  return set;
}

double metric(const SweepRecord& r, const std::string& key, double missing) {
  return io::summary_number(r.values, key, missing);
}

bool has_metric(const SweepRecord& r, const std::string& key) {
  for (const auto& kv : r.values) {
    if (kv.first == key) return true;
  }
  return false;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

struct Problem {
  const TuneSpec* spec;
  int threads;
  bool quiet;
  int dof;
  TuneOutcome* outcome;
  int start = 0;
  std::chrono::steady_clock::time_point t0;
  const std::atomic<bool>* stop = nullptr;

  bool stopped() const { return stop != nullptr && stop->load(std::memory_order_relaxed); }
};

std::vector<std::vector<double>> unpack(const Problem& p, const double* x) {
  std::vector<std::vector<double>> gains;
  std::size_t j = 0;
  for (const TuneFree& f : p.spec->free) {
    std::vector<double> g;
    // Twelve significant digits: the base gains come back as written (exp(log(400)) is
    // 399.9999999999999), and tuned.yaml reads cleanly; far below what a run can tell apart.
    for (std::size_t i = 0; i < f.min.size(); ++i) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.12g", std::exp(x[j++]));
      g.push_back(std::strtod(buf, nullptr));
    }
    gains.push_back(std::move(g));
  }
  return gains;
}

// The nominal scenario and every variation with these gains, run in parallel; nominal first.
std::vector<SweepRecord> run_all(const Problem& p, const std::vector<std::vector<double>>& gains) {
  const TuneSpec& spec = *p.spec;
  std::vector<std::vector<scenario::Override>> runs;
  runs.push_back(gain_overrides(spec, gains));
  for (const auto& v : spec.variations) {
    std::vector<scenario::Override> set = runs.front();
    set.insert(set.end(), v.begin(), v.end());
    runs.push_back(set);
  }
  std::vector<SweepRecord> records(runs.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < runs.size();) {
      records[k] = run_in_memory(spec.base, runs[k], p.stop, spec.base_setup.get());
    }
  };
  std::vector<std::thread> pool;
  const int n = std::max(1, std::min<int>(p.threads, static_cast<int>(runs.size())));
  for (int t = 0; t < n; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return records;
}

// One run's part of the evaluation: its errors and clamps, and the worst case so far of the
// objective and the constraints.
void score_run(const Problem& p, const SweepRecord& r, TuneEvaluation& e) {
  std::vector<double> err;
  double clamps = 0.0, score = 0.0, sum_sq = 0.0;
  for (int j = 0; j < p.dof; ++j) {
    std::string jj = "[";  // built in place: "[" + to_string trips GCC 12's false -Wrestrict
    jj += std::to_string(j);
    jj += ']';
    const double m = metric(r, "tracking_error.max_abs_after_settle_rad" + jj, kFailedObjective);
    const double rms = metric(r, "tracking_error.rms_after_settle_rad" + jj, kFailedObjective);
    err.push_back(m);
    score = std::max(score, m);
    sum_sq += rms * rms;
    clamps += metric(r, "torque.clamp_count" + jj, 1.0);
    e.clamp_margin =
        std::max(e.clamp_margin, metric(r, "torque.max_command_to_limit" + jj, 2.0) - 1.0);
  }
  if (p.spec->objective == "rms_error_after_settle") score = std::sqrt(sum_sq / p.dof);
  std::string failure;
  if (r.status != "completed" || !std::isfinite(score)) {
    e.failed_run = true;
    score = kFailedObjective;
    failure = r.status == "completed" ? "a non-finite error" : "failed";
    for (const auto& [key, value] : r.metrics) {
      if (key == "failure" && !value.empty()) failure = value;
    }
  }
  e.failures.push_back(failure);
  // The certificate: the run's largest measured error against the certified tube. A law
  // without one has no certificate keys (nothing to hold); a null radius is not certified.
  if (has_metric(r, "certificate.tube_radius_rad")) {
    const double tube = metric(r, "certificate.tube_radius_rad", NAN);
    const double max_error = metric(r, "certificate.max_error_rad", NAN);
    e.certificate_margin =
        std::max(e.certificate_margin,
                 std::isfinite(tube) && std::isfinite(max_error) ? max_error - tube : 1.0);
  }
  e.objective = std::max(e.objective, score);
  e.errors.push_back(err);
  e.clamps.push_back(clamps);
}

// Into the history (the best feasible one kept), with a progress line unless quiet.
void record(Problem& p, const TuneEvaluation& e) {
  TuneOutcome& o = *p.outcome;
  o.history.push_back(e);
  if (e.feasible &&
      (o.best < 0 || e.objective < o.history[static_cast<std::size_t>(o.best)].objective)) {
    o.best = e.index;
  }
  if (!p.quiet) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.t0).count();
    char objective[48] = "none (a run failed)";  // a failed run's objective is a placeholder
    if (!e.failed_run) std::snprintf(objective, sizeof objective, "%.4g", e.objective);
    std::fprintf(
        stderr, "tune: evaluation %ld/%ld (start %d): %s %s%s; best %s (%.0f s)\n", e.index + 1,
        p.spec->budget, p.start, p.spec->objective.c_str(), objective,
        e.feasible ? "" : " (infeasible)",
        o.best < 0 ? "none yet"
                   : common::format_readable(o.history[static_cast<std::size_t>(o.best)].objective)
                         .c_str(),
        s);
  }
}

// Runs the nominal scenario and every variation with these gains (in parallel) and scores them.
TuneEvaluation evaluate(Problem& p, const std::vector<std::vector<double>>& gains) {
  // Stopped: no evaluation starts, and one whose runs the stop cut short is not scored (its
  // numbers would be a shorter run's). NLopt ends the search on forced_stop.
  if (p.stopped()) {
    p.outcome->interrupted = true;
    throw nlopt::forced_stop();
  }
  const std::vector<SweepRecord> records = run_all(p, gains);
  if (p.stopped()) {
    p.outcome->interrupted = true;
    throw nlopt::forced_stop();
  }
  TuneEvaluation e;
  e.index = static_cast<long>(p.outcome->history.size());
  e.start = p.start;
  e.gains = gains;
  e.objective = 0.0;
  e.clamp_margin = -1.0;
  e.certificate_margin = -std::numeric_limits<double>::infinity();
  for (const SweepRecord& r : records) score_run(p, r, e);
  if (!std::isfinite(e.certificate_margin)) e.certificate_margin = -1.0;  // no certificate keys
  e.feasible = !e.failed_run && e.clamp_margin <= 0.0 && e.certificate_margin <= 0.0;
  record(p, e);
  return e;
}

struct Callback {
  Problem* problem;
  std::vector<TuneEvaluation>* cache;  // the last evaluation, shared by objective and constraints
};

// NLopt calls the objective, then each constraint, at the same x: one evaluation serves all.
const TuneEvaluation& at(Callback& cb, const std::vector<double>& x) {
  Problem& p = *cb.problem;
  if (cb.cache->empty() || unpack(p, x.data()) != cb.cache->back().gains) {
    cb.cache->clear();
    cb.cache->push_back(evaluate(p, unpack(p, x.data())));
  }
  return cb.cache->back();
}

double objective_fn(const std::vector<double>& x, std::vector<double>&, void* data) {
  auto& cb = *static_cast<Callback*>(data);
  if (static_cast<long>(cb.problem->outcome->history.size()) >= cb.problem->spec->budget &&
      (cb.cache->empty() || unpack(*cb.problem, x.data()) != cb.cache->back().gains)) {
    throw nlopt::forced_stop();
  }
  return std::log(at(cb, x).objective);
}
double clamp_fn(const std::vector<double>& x, std::vector<double>&, void* data) {
  const TuneEvaluation& e = at(*static_cast<Callback*>(data), x);
  return e.failed_run ? 1.0 : e.clamp_margin;
}
double certificate_fn(const std::vector<double>& x, std::vector<double>&, void* data) {
  const TuneEvaluation& e = at(*static_cast<Callback*>(data), x);
  return e.failed_run ? 1.0 : e.certificate_margin;
}

// The second start: the saturated law's designed gains (controller/starting_gains.hpp) for the
// free ones, the base's stiffness alpha beta kept by the design's where alpha is not free. None
// for another law, a design that fails, or no free gain the design has.
std::optional<std::vector<double>> design_start(const scenario::Setup& setup, const TuneSpec& spec,
                                                const std::vector<double>& x0,
                                                const std::vector<double>& lo,
                                                const std::vector<double>& hi) {
  const scenario::Scenario& base = setup.scenario();
  if (base.controller.law != scenario::LawKind::kSaturated) return std::nullopt;
  analysis::StartingGains design;
  try {
    design = scenario::design_starting_gains(base, *setup.controller_model(), *setup.trajectory());
  } catch (const std::exception&) {
    return std::nullopt;
  }
  const control::PassivityGains& d = design.gains;
  bool alpha_free = false;
  for (const TuneFree& f : spec.free) alpha_free |= f.key == "controller.alpha";
  const Vector alpha = alpha_free ? d.alpha : base.controller.gains.alpha;
  const Vector beta = analysis::beta_keeping_stiffness(design, alpha);
  std::vector<double> x = x0;
  bool any = false;
  std::size_t at = 0;
  for (const TuneFree& f : spec.free) {
    const Vector* v = f.key == "controller.alpha"  ? &d.alpha
                      : f.key == "controller.beta" ? &beta
                      : f.key == "controller.K_c"  ? &d.k_c
                      : f.key == "controller.R_c"  ? &d.r_c
                                                   : nullptr;
    for (std::size_t i = 0; i < f.min.size(); ++i, ++at) {
      if (v == nullptr || static_cast<Eigen::Index>(i) >= v->size()) continue;
      x[at] = std::clamp(std::log((*v)(static_cast<Eigen::Index>(i))), lo[at], hi[at]);
      any = true;
    }
  }
  if (!any) return std::nullopt;
  return x;
}

}  // namespace

TuneOutcome run_tune(const TuneSpec& spec, int threads, bool quiet, const std::atomic<bool>* stop) {
  TuneOutcome outcome;
  const scenario::Scenario& base = spec.base_setup->scenario();
  Problem p{&spec,
            threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()),
            quiet,
            base.dof(),
            &outcome,
            0,
            std::chrono::steady_clock::now(),
            stop};
  // The search space: log of every free gain entry, within its bounds.
  std::vector<double> lo, hi, x0;
  for (const TuneFree& f : spec.free) {
    // The base scenario's own value of this gain starts the first search.
    const YAML::Node node = [&] {
      YAML::Node n = YAML::Load(base.resolved_yaml);
      std::size_t dot = 0;
      std::string key = f.key;
      while ((dot = key.find('.')) != std::string::npos) {
        n.reset(n[key.substr(0, dot)]);
        key = key.substr(dot + 1);
      }
      return n[key];
    }();
    for (std::size_t i = 0; i < f.min.size(); ++i) {
      lo.push_back(std::log(f.min[i]));
      hi.push_back(std::log(f.max[i]));
      double start = std::sqrt(f.min[i] * f.max[i]);
      if (node && node.IsSequence() && i < node.size()) start = node[i].as<double>(start);
      x0.push_back(std::clamp(std::log(start), lo.back(), hi.back()));
    }
  }
  const unsigned dim = static_cast<unsigned>(x0.size());
  const int starts = static_cast<int>(std::clamp(spec.budget / 40, 1L, 4L));
  const std::optional<std::vector<double>> designed =
      design_start(*spec.base_setup, spec, x0, lo, hi);
  std::vector<TuneEvaluation> cache;
  Callback cb{&p, &cache};
  for (int s = 0; s < starts && static_cast<long>(outcome.history.size()) < spec.budget &&
                  !outcome.interrupted;
       ++s) {
    p.start = s;
    std::vector<double> x = x0;
    if (s == 1 && designed) {
      x = *designed;
    } else if (s > 0) {
      for (unsigned i = 0; i < dim; ++i) {
        const std::uint64_t h = splitmix64(splitmix64(spec.seed + static_cast<unsigned>(s)) ^ i);
        const double u = (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
        x[i] = lo[i] + (hi[i] - lo[i]) * u;
      }
    }
    nlopt::opt opt(nlopt::LN_COBYLA, dim);
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_min_objective(objective_fn, &cb);
    opt.add_inequality_constraint(clamp_fn, &cb, 1e-6);
    opt.add_inequality_constraint(certificate_fn, &cb, 1e-6);
    const long left = spec.budget - static_cast<long>(outcome.history.size());
    opt.set_maxeval(static_cast<int>(std::max(1L, left / (starts - s))));
    opt.set_xtol_rel(1e-4);
    // A first step of a quarter of each log-range: big enough to leave a poor start.
    std::vector<double> step(dim);
    for (unsigned i = 0; i < dim; ++i) step[i] = std::max(1e-3, 0.25 * (hi[i] - lo[i]));
    opt.set_initial_step(step);
    double value = 0.0;
    try {
      opt.optimize(x, value);
    } catch (const nlopt::forced_stop&) {
    } catch (const nlopt::roundoff_limited&) {
    }
  }
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - p.t0).count();
  return outcome;
}

namespace {

// Per joint, the largest of the runs' errors (the worst case over the variations).
std::vector<double> worst_case(const TuneEvaluation& e) {
  std::vector<double> w(e.errors.front().size(), 0.0);
  for (const auto& run : e.errors) {
    for (std::size_t j = 0; j < w.size(); ++j) w[j] = std::max(w[j], run[j]);
  }
  return w;
}

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

void write_evaluation(YAML::Emitter& out, const TuneSpec& spec, const TuneEvaluation& e) {
  out << YAML::BeginMap;
  out << YAML::Key << "evaluation" << YAML::Value << e.index;
  out << YAML::Key << "gains" << YAML::Value << YAML::BeginMap;
  for (std::size_t k = 0; k < spec.free.size(); ++k) {
    out << YAML::Key << spec.free[k].key << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double g : e.gains[k]) out << common::format_number(g);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
  // A failed run has no error to show (its numbers are the search's placeholder): null, and
  // the failure named below; the worst case over runs one of which failed is not a number.
  auto errors = [&out](const std::vector<double>& v, bool measured) {
    if (!measured) {
      out << YAML::Null;
      return;
    }
    out << YAML::Flow << YAML::BeginSeq;
    for (double x : v) out << common::format_number(x);
    out << YAML::EndSeq;
  };
  out << YAML::Key << "nominal_max_abs_error_after_settle_rad" << YAML::Value;
  errors(e.errors.front(), e.failures.front().empty());
  out << YAML::Key << "worst_case_max_abs_error_after_settle_rad" << YAML::Value;
  errors(worst_case(e), !e.failed_run);
  out << YAML::Key << "failed_runs" << YAML::Value << YAML::BeginSeq;
  for (std::size_t k = 0; k < e.failures.size(); ++k) {
    if (e.failures[k].empty()) continue;
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "run" << YAML::Value
        << (k == 0 ? std::string("nominal") : "variations[" + std::to_string(k - 1) + "]")
        << YAML::Key << "failure" << YAML::Value << e.failures[k] << YAML::EndMap;
  }
  out << YAML::EndSeq;
  // The clamps and the command-to-limit ratio over the runs: placeholders for a failed run (the
  // search's constraint values), so null when any failed.
  double clamps = 0.0;
  for (double c : e.clamps) clamps += c;
  out << YAML::Key << "clamped_ticks" << YAML::Value;
  if (e.failed_run) {
    out << YAML::Null;
  } else {
    out << common::format_number(clamps);
  }
  out << YAML::Key << "max_command_to_limit" << YAML::Value;
  if (e.failed_run) {
    out << YAML::Null;
  } else {
    out << common::format_number(e.clamp_margin + 1.0);
  }
  out << YAML::Key << "certificate_margin_rad" << YAML::Value
      << common::format_number(-e.certificate_margin);
  out << YAML::Key << "feasible" << YAML::Value << e.feasible;
  out << YAML::EndMap;
}

// A before/after run folder: the nominal scenario with these gains, its files and figures.
void write_run(const TuneSpec& spec, const TuneEvaluation& e, const fs::path& dir) {
  const std::shared_ptr<const scenario::Setup> setup =
      scenario::load_setup(spec.base, gain_overrides(spec, e.gains), spec.base_setup.get());
  const sim::Result r = scenario::run_scenario(*setup);
  io::write_run_folder(dir.string(), setup->scenario(), r);
  (void)io::make_run_figures(dir.string(),
                             io::trajectory_file_name(setup->scenario().output.format));
}

// history.csv: a row an evaluation, its gains last (one column per free entry).
std::string history_csv(const TuneSpec& spec, const TuneOutcome& o) {
  std::string csv =
      "evaluation,start,objective,feasible,max_command_to_limit,certificate_margin_rad";
  for (const TuneFree& f : spec.free) {
    for (std::size_t i = 0; i < f.min.size(); ++i)
      csv += "," + f.key + "[" + std::to_string(i) + "]";
  }
  csv += "\n";
  for (const TuneEvaluation& e : o.history) {
    // Appended piece by piece ("," + text trips GCC 12's false -Wrestrict).
    auto cell = [&csv](const std::string& text) {
      csv += ',';
      csv += text;
    };
    csv += std::to_string(e.index);
    cell(std::to_string(e.start));
    cell(e.failed_run ? "" : common::format_number(e.objective));  // a failed run: no objective
    cell(e.feasible ? "1" : "0");
    cell(e.failed_run ? "" : common::format_number(e.clamp_margin + 1.0));
    cell(common::format_number(-e.certificate_margin));
    for (const auto& g : e.gains) {
      for (double x : g) cell(common::format_number(x));
    }
    csv += "\n";
  }
  return csv;
}

// summary.yaml: the base gains (before) against the best feasible evaluation (after, null when
// there is none).
std::string summary_yaml(const TuneSpec& spec, const TuneOutcome& o) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "objective" << YAML::Value << spec.objective;
  out << YAML::Key << "interrupted" << YAML::Value << o.interrupted;
  out << YAML::Key << "evaluations" << YAML::Value << static_cast<long>(o.history.size());
  out << YAML::Key << "runs_per_evaluation" << YAML::Value
      << static_cast<long>(1 + spec.variations.size());
  out << YAML::Key << "wall_time_s" << YAML::Value
      << common::format_number(std::round(o.wall_s * 10) / 10);
  out << YAML::Key << "before" << YAML::Value;
  if (o.history.empty()) {  // stopped before the base's evaluation finished
    out << YAML::Null << YAML::Key << "after" << YAML::Value << YAML::Null << YAML::EndMap;
    return "# pera tune summary: interrupted before the first evaluation finished\n" +
           std::string(out.c_str()) + "\n";
  }
  const TuneEvaluation& before = o.history.front();
  write_evaluation(out, spec, before);
  out << YAML::Key << "after" << YAML::Value;
  if (o.best >= 0) {
    const TuneEvaluation& after = o.history[static_cast<std::size_t>(o.best)];
    write_evaluation(out, spec, after);
    // A ratio to a failed base run's placeholder would be no measurement: null.
    auto ratio = [&out](bool measured, double b, double a) {
      if (measured) {
        out << common::format_number(b / a);
      } else {
        out << YAML::Null;
      }
    };
    out << YAML::Key << "nominal_improvement" << YAML::Value;
    ratio(before.failures.front().empty(), max_of(before.errors.front()),
          max_of(after.errors.front()));
    out << YAML::Key << "worst_case_improvement" << YAML::Value;
    ratio(!before.failed_run, max_of(worst_case(before)), max_of(worst_case(after)));
  } else {
    out << YAML::Null;
  }
  out << YAML::EndMap;
  return "# pera tune summary: before = the base gains, after = the best feasible "
         "evaluation\n" +
         std::string(out.c_str()) + "\n";
}

// The line that says what the tuning gained, nominal and worst case.
std::string gain_line(const TuneOutcome& o, const TuneEvaluation& before,
                      const TuneEvaluation& after) {
  // The base's error where its run failed is the search's placeholder: said as "a failed run".
  const std::string nominal_before = before.failures.front().empty()
                                         ? common::format_readable(max_of(before.errors.front()))
                                         : "a failed run";
  const std::string worst_before =
      before.failed_run ? "a failed run" : common::format_readable(max_of(worst_case(before)));
  char line[256];
  std::snprintf(line, sizeof line,
                "%zu evaluations in %.0f s: max error after settle %s -> %s rad nominal, %s -> %s "
                "worst case",
                o.history.size(), o.wall_s, nominal_before.c_str(),
                common::format_readable(max_of(after.errors.front())).c_str(), worst_before.c_str(),
                common::format_readable(max_of(worst_case(after))).c_str());
  return line;
}

}  // namespace

io::StudyFolder claim_tune_folder(const TuneSpec& spec, const std::string& dir) {
  // Any tune's folder is taken: a tune does not resume, it replaces the previous tune's outputs
  // (the marker then names the new tune file).
  return io::StudyFolder::claim(
      dir, "tune", "tune_file: " + fs::absolute(spec.source).lexically_normal().string() + "\n",
      [](const std::string&) { return std::string(); }, {"before", "after"});
}

std::vector<std::string> write_tune_outputs(const TuneSpec& spec, const TuneOutcome& o,
                                            const std::string& dir) {
  const io::StudyFolder folder = claim_tune_folder(spec, dir);
  return write_tune_outputs(spec, o, folder);
}

std::vector<std::string> write_tune_outputs(const TuneSpec& spec, const TuneOutcome& o,
                                            const io::StudyFolder& folder) {
  const fs::path& dir = folder.path();
  const std::string dir_text = dir.string();
  // The folder as printed: a name with control characters in it is escaped, never echoed raw.
  const std::string shown = common::without_control_characters(dir_text);
  std::vector<std::string> lines;
  common::write_file_atomically((dir / "history.csv").string(), history_csv(spec, o));
  common::write_file_atomically((dir / "summary.yaml").string(), summary_yaml(spec, o));
  if (o.interrupted || o.best < 0) {
    // No tuned gains this time: a previous tune's tuned.yaml, runs and plot must not stay
    // beside a summary that says otherwise (only the files pera tune writes are removed).
    for (const char* stale : {"tuned.yaml", "before", "after", "history.png"}) {
      std::error_code ec;
      fs::remove_all(dir / stale, ec);
    }
  }
  if (o.interrupted) {
    lines.push_back("interrupted after " + std::to_string(o.history.size()) +
                    " evaluations: they are in " + shown + "/history.csv" +
                    " and summary.yaml; no tuned.yaml, no before/after runs (pera tune starts "
                    "afresh when run again)");
    return lines;
  }
  if (o.best < 0) {
    lines.push_back(
        "no evaluation met the constraints (no clamping, certificate, no failed run): "
        "no tuned.yaml; see " +
        shown + "/history.csv");
    return lines;
  }
  const TuneEvaluation& before = o.history.front();
  const TuneEvaluation& after = o.history[static_cast<std::size_t>(o.best)];
  common::write_file_atomically(
      (dir / "tuned.yaml").string(),
      standalone_scenario(spec.base, gain_overrides(spec, after.gains),
                          spec.base_setup->scenario().name + "_tuned",
                          "Tuned by pera tune " + spec.source + " (evaluation " +
                              std::to_string(after.index) + "): pera run tuned.yaml"));
  write_run(spec, before, folder.subfolder("before"));
  write_run(spec, after, folder.subfolder("after"));
  (void)io::run_plot_script_for(common::tools_dir() + "/plot_tune.py", dir_text);
  lines.push_back(gain_line(o, before, after));
  lines.push_back("tuned gains in " + shown + "/tuned.yaml" + "; before/ and after/ runs, " +
                  "history.csv, summary.yaml");
  return lines;
}

}  // namespace pera::studies
