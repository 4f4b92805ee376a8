#include "experiments/corpus_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "bridge/run_output.h"
#include "experiments/executor.h"
#include "experiments/run_dir.h"

namespace autonovi::experiments {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The last non-empty line of the run's output (exit 2 leaves no status.json
// and says "autonovi run: error: ..."; a dying SUMO prints its assertion).
std::string LastLine(const fs::path& log) {
  std::ifstream f(log);
  std::string line, last;
  while (std::getline(f, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

std::string Yn(const std::optional<bool>& b) { return b ? (*b ? "yes" : "no") : "n/a"; }
std::string Int(const std::optional<int>& v) { return v ? std::to_string(*v) : "n/a"; }
std::string Real(const std::optional<double>& v, int digits = 1) {
  return v ? fmt::format("{:.{}f}", *v, digits) : "n/a";
}

// corpus.csv keeps one line per run: a multi-line text (an error quoting
// SUMO's output) is joined with spaces.
std::string OneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

std::string MdCell(std::string s) {
  for (char& c : s) {
    if (c == '|' || c == '\n') c = ' ';
  }
  return s;
}

std::string DriverLabel(const std::string& d) { return d == "autonovi" ? "AutonoVi" : d == "sumo" ? "SUMO driver" : d; }

// "k/n" with n/a when nothing is known.
std::string Count(int value, int known, int runs) {
  if (known == 0) return "n/a";
  return known == runs ? std::to_string(value) : fmt::format("{} (of {} runs with the field)", value, known);
}

}  // namespace

std::string CorpusRunDir(const std::string& out_dir, const std::string& case_name, const std::string& driver) {
  return (fs::path(out_dir) / "runs" / fmt::format("{}-{}", case_name, driver)).string();
}

CorpusRun CorpusRunFromMetrics(const std::string& case_name, const std::string& driver, const std::string& run_dir,
                               const std::optional<RunMetrics>& metrics, const std::string& state,
                               const std::string& error) {
  CorpusRun r;
  r.case_name = case_name;
  r.driver = driver;
  r.run_dir = run_dir;
  r.state = state;
  r.error = error;
  r.has_metrics = metrics.has_value();
  if (metrics) {
    const RunMetrics& m = *metrics;
    if (m.verdict) {
      r.passed = m.verdict->passed;
      r.verdict = m.verdict->reasons;
    }
    r.completed = m.completed;
    r.collisions = m.collisions;
    r.collisions_at_fault = m.collisions_ego_at_fault;
    r.travel_time_s = m.travel_time_s;
    r.depart_delay_s = m.depart_delay_s;
    r.max_standstill_s = m.max_standstill_s;
    r.max_standstill_outside_red_s = m.max_standstill_outside_red_s ? m.max_standstill_outside_red_s
                                                                    : std::optional<double>(m.max_standstill_s);
    r.aborted = m.aborted;
    const std::string prefix = kComfortPrefix;
    for (const MetricColumn& c : MetricColumns(m)) {
      if (c.key.rfind(prefix, 0) == 0) r.comfort.push_back({c.key.substr(prefix.size()), c.value});
    }
  }
  if (r.error.empty() && !r.aborted.empty()) r.error = "SUMO aborted: " + r.aborted;
  return r;
}

CorpusRun ReadCorpusRun(const std::string& case_name, const std::string& driver, const std::string& run_dir) {
  const fs::path dir(run_dir);
  const auto status = ReadRunStatus(run_dir);
  std::string metrics_error;
  const std::optional<RunMetrics> metrics = ReadMetricsJson(run_dir, &metrics_error);
  std::string state = "missing", error;
  if (status) {
    if (!status->state.empty()) state = status->state;
    error = status->error;
  }
  if (error.empty() && state == "done" && !metrics) error = metrics_error;
  if (error.empty() && state != "done") {
    if (!fs::exists(dir)) {
      error = "not run";
    } else {
      // exit.json: written by `corpus run` when the child ends.
      std::string how = state == "missing" ? "no status.json" : "run did not finish (state " + state + ")";
      if (const auto ex = ReadTaskExit(run_dir)) {
        how += ex->signal != 0 ? fmt::format(", killed by signal {}", ex->signal) : fmt::format(", exit {}", ex->exit_code);
      }
      const std::string last = LastLine(dir / "stdout.log");
      error = last.empty() ? how : how + ": " + last;
    }
  }
  return CorpusRunFromMetrics(case_name, driver, run_dir, metrics, state, error);
}

std::optional<double> GeometricMean(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  double log_sum = 0.0;
  for (double v : values) {
    if (!std::isfinite(v) || v <= 0.0) {
      throw std::invalid_argument(fmt::format("GeometricMean: value {} is not positive and finite", v));
    }
    log_sum += std::log(v);
  }
  return std::exp(log_sum / static_cast<double>(values.size()));
}

std::optional<bool> IsDeadlock(const CorpusRun& av, const CorpusRun& sumo) {
  const std::optional<double>& a = av.max_standstill_outside_red_s;
  const std::optional<double>& s = sumo.max_standstill_outside_red_s;
  if (av.Failed() || sumo.Failed() || !a) return std::nullopt;
  if (*a <= kDeadlockStandstillS) return false;
  if (s && *s <= kDeadlockStandstillS) return true;
  if (sumo.completed && av.completed) return *sumo.completed && !*av.completed;
  return s ? std::optional<bool>(false) : std::nullopt;
}

CorpusHeadline ComputeHeadline(const std::vector<CorpusRun>& runs) {
  CorpusHeadline h;
  std::map<std::string, std::map<std::string, const CorpusRun*>> by_case;
  for (const CorpusRun& r : runs) {
    by_case[r.case_name][r.driver] = &r;
    DriverTotals& t = h.drivers[r.driver];
    if (r.NotRun()) {
      ++t.not_run;
      continue;
    }
    ++t.runs;
    if (r.Failed()) ++t.failed;
    if (r.passed) {
      ++t.passed_known;
      t.passed += *r.passed ? 1 : 0;
    }
    if (r.collisions) {
      ++t.collisions_known;
      t.collisions += *r.collisions;
    }
    if (r.collisions_at_fault) {
      ++t.at_fault_known;
      t.at_fault += *r.collisions_at_fault;
    }
    if (r.completed) {
      ++t.completed_known;
      t.completed += *r.completed ? 1 : 0;
    }
  }
  std::vector<double> ratios, clean_ratios;
  for (const auto& [name, drivers] : by_case) {
    const auto av = drivers.find("autonovi");
    const auto su = drivers.find("sumo");
    if (av == drivers.end() || su == drivers.end()) continue;
    const CorpusRun& a = *av->second;
    const CorpusRun& s = *su->second;
    if (s.completed.value_or(false) && !a.Failed()) {
      ++h.sumo_completed;
      if (a.completed.value_or(false)) ++h.autonovi_completed_where_sumo;
    }
    const bool both_timed = a.completed.value_or(false) && s.completed.value_or(false) && a.travel_time_s &&
                            s.travel_time_s && *a.travel_time_s > 0.0 && *s.travel_time_s > 0.0;
    if (both_timed) {
      ++h.both_completed;
      ratios.push_back(*a.travel_time_s / *s.travel_time_s);
    }
    if (s.completed.value_or(false) && s.collisions == 0 && !a.Failed()) {
      ++h.sumo_clean;
      if (a.completed.value_or(false)) {
        ++h.autonovi_completed_where_clean;
      } else {
        h.clean_not_completed.push_back(name);
      }
      if (both_timed) {
        ++h.both_completed_clean;
        clean_ratios.push_back(*a.travel_time_s / *s.travel_time_s);
      }
    }
    if (const auto d = IsDeadlock(a, s)) {
      ++h.deadlock_known;
      if (*d) {
        ++h.deadlocks;
        h.deadlock_cases.push_back(name);
      }
    }
  }
  h.travel_time_ratio = GeometricMean(ratios);
  h.travel_time_ratio_clean = GeometricMean(clean_ratios);
  return h;
}

CorpusHeadline WriteCorpusReport(const std::string& out_dir, const std::vector<CorpusCase>& cases,
                                 const std::vector<std::string>& drivers) {
  std::vector<CorpusRun> runs;
  for (const CorpusCase& c : cases) {
    for (const auto& d : drivers) runs.push_back(ReadCorpusRun(c.name, d, CorpusRunDir(out_dir, c.name, d)));
  }
  const CorpusHeadline h = ComputeHeadline(runs);
  // Comfort columns only when some run reports them.
  std::set<std::string> comfort_keys;
  for (const CorpusRun& r : runs) {
    for (const MetricColumn& c : r.comfort) comfort_keys.insert(c.key);
  }
  fs::create_directories(out_dir);
  {
    std::vector<std::string> header = {"case",     "kind",   "vehicle",   "density",    "route_length_m",
                                       "driver",   "state",  "error",     "passed",     "completed",
                                       "collisions", "collisions_at_fault", "travel_time_s", "depart_delay_s",
                                       "max_standstill_s", "aborted", "verdict"};
    for (const auto& k : comfort_keys) header.push_back("comfort_" + k);
    header.push_back("run_dir");
    bridge::CsvWriter f;
    f.Open((fs::path(out_dir) / "corpus.csv").string(), header);
    size_t i = 0;
    for (const CorpusCase& c : cases) {
      for (size_t k = 0; k < drivers.size(); ++k, ++i) {
        const CorpusRun& r = runs[i];
        std::string verdict;
        for (const auto& v : r.verdict) verdict += (verdict.empty() ? "" : "; ") + v;
        std::vector<std::string> row = {c.name,
                                        c.generator.value("kind", ""),
                                        c.vehicle,
                                        c.generator.value("density", ""),
                                        fmt::format("{:.0f}", c.route_length_m),
                                        r.driver,
                                        r.state,
                                        OneLine(r.error),
                                        Yn(r.passed),
                                        Yn(r.completed),
                                        Int(r.collisions),
                                        Int(r.collisions_at_fault),
                                        Real(r.travel_time_s, 2),
                                        Real(r.depart_delay_s, 2),
                                        Real(r.max_standstill_s, 2),
                                        OneLine(r.aborted),
                                        OneLine(verdict)};
        for (const auto& key : comfort_keys) {
          std::string cell = "n/a";
          if (const json* v = FindMetric(r.comfort, key); v != nullptr && !v->is_null()) {
            cell = v->is_number() ? fmt::format("{:.3g}", v->get<double>()) : v->dump();
          }
          row.push_back(OneLine(cell));
        }
        row.push_back(r.run_dir);
        f.Row(row);
      }
    }
  }
  {
    const fs::path p = fs::path(out_dir) / "corpus.md";
    std::ofstream f(p);
    if (!f) throw std::runtime_error(fmt::format("cannot write {}", p.string()));
    f << "# Corpus results\n\n";
    f << fmt::format("{} cases x {} drivers, run directories under `{}`.\n\n", cases.size(), drivers.size(),
                     (fs::path(out_dir) / "runs").string());
    f << "## Headline\n\n| | ";
    for (const auto& d : drivers) f << DriverLabel(d) << " | ";
    f << "\n|---|";
    for (size_t k = 0; k < drivers.size(); ++k) f << "---|";
    f << "\n";
    auto row = [&](const std::string& label, auto cell) {
      f << "| " << label << " | ";
      for (const auto& d : drivers) {
        const auto it = h.drivers.find(d);
        f << (it == h.drivers.end() ? std::string("n/a") : cell(it->second)) << " | ";
      }
      f << "\n";
    };
    row("runs", [](const DriverTotals& t) { return std::to_string(t.runs); });
    row("not run (yet)", [](const DriverTotals& t) { return std::to_string(t.not_run); });
    row("failed (SUMO died, bad input)", [](const DriverTotals& t) { return std::to_string(t.failed); });
    row("passed", [](const DriverTotals& t) { return Count(t.passed, t.passed_known, t.runs); });
    row("at-fault collisions", [](const DriverTotals& t) { return Count(t.at_fault, t.at_fault_known, t.runs); });
    row("collisions (all)", [](const DriverTotals& t) { return Count(t.collisions, t.collisions_known, t.runs); });
    row("completed", [](const DriverTotals& t) { return Count(t.completed, t.completed_known, t.runs); });
    f << "\n";
    const bool both = std::find(drivers.begin(), drivers.end(), "autonovi") != drivers.end() &&
                      std::find(drivers.begin(), drivers.end(), "sumo") != drivers.end();
    if (both) {
      f << fmt::format("- AutonoVi completes {} of the {} cases SUMO's driver completes.\n",
                       h.autonovi_completed_where_sumo, h.sumo_completed);
      f << fmt::format("- Travel time AutonoVi / SUMO driver, geometric mean over the {} cases both complete: {}.\n",
                       h.both_completed, h.travel_time_ratio ? fmt::format("{:.3f}", *h.travel_time_ratio) : "n/a");
      f << fmt::format(
          "- SUMO-clean cases (SUMO's driver completes them with no collision): AutonoVi completes {} of {}; "
          "travel-time ratio over the {} both complete: {}.{}\n",
          h.autonovi_completed_where_clean, h.sumo_clean, h.both_completed_clean,
          h.travel_time_ratio_clean ? fmt::format("{:.3f}", *h.travel_time_ratio_clean) : "n/a",
          h.clean_not_completed.empty() ? std::string()
                                        : fmt::format(" Not completed: {}.", fmt::join(h.clean_not_completed, ", ")));
      f << fmt::format(
          "- Deadlocks (AutonoVi stands more than {:.0f} s while SUMO's driver moves on): {}{}.\n",
          kDeadlockStandstillS, h.deadlock_known > 0 ? std::to_string(h.deadlocks) : "n/a",
          h.deadlock_known > 0 && h.deadlock_known < static_cast<int>(cases.size())
              ? fmt::format(" (of {} cases with the standstill recorded)", h.deadlock_known)
              : "");
      if (!h.deadlock_cases.empty()) {
        std::string list;
        for (const auto& c : h.deadlock_cases) list += (list.empty() ? "" : ", ") + c;
        f << "  Cases: " << list << ".\n";
      }
    }
    // By kind of network: where each driver gets through.
    {
      std::map<std::string, std::vector<CorpusRun>> by_kind;
      size_t j = 0;
      for (const CorpusCase& c : cases) {
        for (size_t k = 0; k < drivers.size(); ++k, ++j) by_kind[c.generator.value("kind", "?")].push_back(runs[j]);
      }
      f << "\n## By kind\n\n| kind | cases |";
      for (const auto& d : drivers) f << fmt::format(" {0} completed | {0} at-fault | {0} failed |", DriverLabel(d));
      f << "\n|---|---|";
      for (size_t k = 0; k < drivers.size(); ++k) f << "---|---|---|";
      f << "\n";
      for (const auto& [kind, rows] : by_kind) {
        const CorpusHeadline kh = ComputeHeadline(rows);
        f << "| " << kind << " | " << rows.size() / drivers.size() << " |";
        for (const auto& d : drivers) {
          const auto it = kh.drivers.find(d);
          if (it == kh.drivers.end()) {
            f << " n/a | n/a | n/a |";
            continue;
          }
          const DriverTotals& t = it->second;
          f << " " << Count(t.completed, t.completed_known, t.runs) << " | "
            << Count(t.at_fault, t.at_fault_known, t.runs) << " | " << t.failed << " |";
        }
        f << "\n";
      }
    }
    f << "\n## Cases\n\n| case | vehicle | traffic | route m |";
    for (const auto& d : drivers) {
      const std::string l = DriverLabel(d);
      f << fmt::format(" {0} passed | {0} at-fault | {0} completed | {0} time s | {0} standstill s |", l);
    }
    f << "\n|---|---|---|---|";
    for (size_t k = 0; k < drivers.size(); ++k) f << "---|---|---|---|---|";
    f << "\n";
    size_t i = 0;
    std::vector<std::string> notes;
    for (const CorpusCase& c : cases) {
      f << "| " << c.name << " | " << c.vehicle << " | " << c.generator.value("density", "") << " | "
        << fmt::format("{:.0f}", c.route_length_m) << " |";
      for (size_t k = 0; k < drivers.size(); ++k, ++i) {
        const CorpusRun& r = runs[i];
        if (r.NotRun()) {
          f << " not run | | | | |";
        } else if (r.Failed() && !r.has_metrics) {
          f << " FAILED | | | | |";
        } else {
          f << " " << Yn(r.passed) << (r.Failed() ? " (failed)" : "") << " | " << Int(r.collisions_at_fault)
            << " | " << Yn(r.completed) << " | " << Real(r.travel_time_s) << " | " << Real(r.max_standstill_s)
            << " |";
        }
        if (r.Failed()) notes.push_back(fmt::format("{} {}: {}", c.name, DriverLabel(r.driver), MdCell(r.error)));
      }
      f << "\n";
    }
    if (!notes.empty()) {
      f << "\n## Failed runs\n\n";
      for (const auto& n : notes) f << "- " << n << "\n";
    }
    if (!comfort_keys.empty()) f << "\nComfort measures are in corpus.csv (columns comfort_*).\n";
  }
  return h;
}

}  // namespace autonovi::experiments
