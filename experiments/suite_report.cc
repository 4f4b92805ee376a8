#include "experiments/suite_report.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "experiments/cli_registry.h"
#include "experiments/run_dir.h"

namespace autonovi::experiments {

namespace fs = std::filesystem;

namespace {

// Columns of results.csv and of the report: (metrics.json key, header).
struct Column {
  const char* key;
  const char* header;
};
const Column kColumns[] = {
    {"passed", "passed"},
    {"completed", "completed"},
    {"travel_time_s", "travel_time_s"},
    {"distance_m", "distance_m"},
    {"collisions", "collisions"},
    {"collisions_at_fault", "collisions_at_fault"},
    {"sumo_collisions", "sumo_collisions"},
    {"depart_delay_s", "depart_delay_s"},
    {"max_standstill_s", "max_standstill_s"},
    {"min_gap_m.vehicle", "min_gap_vehicle_m"},
    {"min_gap_m.pedestrian", "min_gap_pedestrian_m"},
    {"min_gap_m.cyclist", "min_gap_cyclist_m"},
    {"min_ttc_s", "min_ttc_s"},
    {"ssm_min_ttc_s", "ssm_min_ttc_s"},
    {"red_light_violations", "red_light_violations"},
    {"stop_sign_violations", "stop_sign_violations"},
    {"lane_changes", "lane_changes"},
    {"max_abs_accel_mps2", "max_abs_accel_mps2"},
    {"max_abs_lat_accel_mps2", "max_abs_lat_accel_mps2"},
    {"max_abs_jerk_mps3", "max_abs_jerk_mps3"},
    {"max_speed_mps", "max_speed_mps"},
    {"planner_ms.p50", "planner_p50_ms"},
    {"planner_ms.p99", "planner_p99_ms"},
    {"planner_ms.max", "planner_max_ms"},
    {"steps", "steps"},
};

// report.md's groups. A metric's key is its metrics.json key (nested keys
// joined by '.', as MetricColumns gives them).
struct ReportMetric {
  const char* key;
  const char* label;
  const char* unit;  // "" for counts and yes/no
  const char* definition;
};
struct ReportGroup {
  const char* title;
  bool autonovi_only;  // SUMO's driver has no values here (the planner's timings)
  std::vector<ReportMetric> metrics;
};
const std::vector<ReportGroup> kReportGroups = {
    {"Outcome",
     false,
     {{"passed", "passed", "", "the run met its scenario's declared outcome (`expect`)"},
      {"completed", "completed", "", "the ego reached its last goal before the end time"},
      {"travel_time_s", "travel time", "s", "from the ego's departure to its arrival, or to the end of the run"},
      {"depart_delay_s", "depart delay", "s",
       "from the requested departure to the step the ego was inserted (its lane clear, SUMO's insertion rule)"},
      {"max_standstill_s", "longest standstill", "s", "the longest time the ego stood still (speed below 0.1 m/s)"}}},
    {"Safety",
     false,
     {{"collisions", "collisions", "", "geometric contacts of the ego's box with another actor's box"},
      {"collisions_at_fault", "at fault", "",
       "of these, the ego's front or side moving into the other (nuPlan's at-fault rule)"},
      {"sumo_collisions", "SUMO collisions", "", "collisions SUMO reported for the ego (its along-lane check)"},
      {"min_gap_m.vehicle", "gap to vehicles", "m", "smallest box-to-box distance to a vehicle"},
      {"min_gap_m.pedestrian", "gap to pedestrians", "m", "smallest box-to-box distance to a pedestrian"},
      {"min_gap_m.cyclist", "gap to cyclists", "m", "smallest box-to-box distance to a cyclist"},
      {"min_ttc_s", "TTC", "s",
       "ours: every perceived actor's box against the ego's at constant velocity (the ego along its heading "
       "or along its lane, whichever meets the actor first), horizon 10 s; README \"Two times to collision\""},
      {"ssm_min_ttc_s", "SSM TTC", "s",
       "SUMO's SSM device: gap along the lanes over the closing speed, vehicles only, logged below 10 s"}}},
    {"Rules of the road",
     false,
     {{"red_light_violations", "red lights", "", "signal stop lines crossed on red"},
      {"stop_sign_violations", "stop signs", "", "stop or all-way-stop lines crossed without having stopped (below 0.1 m/s) within 10 m of them"},
      {"lane_changes", "lane changes", "", "changes between lanes of the same edge"}}},
    {"Comfort",
     false,
     {{"max_abs_accel_mps2", "peak acceleration", "m/s^2", "largest |longitudinal acceleration| per step"},
      {"max_abs_lat_accel_mps2", "peak lateral acceleration", "m/s^2", "largest |speed x yaw rate|, low-pass filtered (tau 0.1 s)"},
      {"max_abs_jerk_mps3", "peak jerk", "m/s^3", "largest |derivative of the low-pass filtered (tau 0.1 s) acceleration|"},
      {"max_speed_mps", "top speed", "m/s", "largest speed"},
      {"comfort.time_outside_normal_s", "outside bounds, normal", "s",
       "time any smoothed quantity is outside nuPlan's comfort bounds, outside emergencies (metrics.json `comfort`)"},
      {"comfort.time_outside_emergency_s", "outside bounds, emergency", "s",
       "the same, during emergencies (the planner's flag, or braking harder than 4.05 m/s^2 is needed)"}}},
    {"Planner timing",
     true,
     {{"planner_ms.p50", "median", "ms", "wall time of one planning update, median over the run"},
      {"planner_ms.p99", "99th percentile", "ms", "the same, 99th percentile"},
      {"planner_ms.max", "max", "ms", "the same, maximum"}}},
};

std::string DriverLabel(const std::string& d) {
  if (d == "autonovi") return "AutonoVi";
  if (d == "sumo") return "SUMO driver";
  return d;
}

std::string Cell(const std::vector<MetricColumn>& m, const char* key) {
  const nlohmann::json* v = FindMetric(m, key);
  if (v == nullptr || v->is_null()) return "";
  if (v->is_boolean()) return v->get<bool>() ? "yes" : "no";
  if (v->is_number_integer()) return std::to_string(v->get<long>());
  if (v->is_number()) return fmt::format("{:.3g}", v->get<double>());
  return v->dump();
}

}  // namespace

bool RunFinished(const std::string& run_dir) {
  const auto s = ReadRunStatus(run_dir);
  return s && s->state == "done" && ReadMetricsJson(run_dir).has_value();
}

SuiteSummary WriteSuiteReport(const std::string& out_dir, const std::vector<SuiteRun>& runs, bool plots) {
  SuiteSummary sum;
  sum.runs = static_cast<int>(runs.size());
  std::vector<std::optional<RunMetrics>> read(runs.size());
  std::vector<std::vector<MetricColumn>> metrics(runs.size());  // empty: no metrics
  std::vector<std::string> errors(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    read[i] = ReadMetricsJson(runs[i].run_dir, &errors[i]);
    SuiteSummary::DriverTotals& t = sum.by_driver[runs[i].driver];
    ++t.runs;
    if (!read[i]) {
      ++sum.failed;
      ++t.no_metrics;
      continue;
    }
    metrics[i] = MetricColumns(*read[i]);
    if (read[i]->verdict) (read[i]->verdict->passed ? t.passed : t.not_passed) += 1;
    t.collisions += read[i]->collisions;
    t.collisions_at_fault += read[i]->collisions_ego_at_fault;
  }
  // results.csv: one row per run.
  {
    const fs::path p = fs::path(out_dir) / "results.csv";
    std::ofstream f(p);
    if (!f) throw std::runtime_error(fmt::format("cannot write {}", p.string()));
    f << "scenario,vehicle,driver,seed,run_dir,error";
    for (const Column& c : kColumns) f << "," << c.header;
    f << "\n";
    for (size_t i = 0; i < runs.size(); ++i) {
      std::string err = errors[i];
      for (char& ch : err) {
        if (ch == ',' || ch == '\n') ch = ';';
      }
      f << runs[i].scenario << "," << runs[i].vehicle << "," << runs[i].driver << "," << runs[i].seed
        << "," << runs[i].run_dir << "," << err;
      for (const Column& c : kColumns) f << "," << Cell(metrics[i], c.key);
      f << "\n";
    }
  }
  std::string plot_note;
  if (plots) {
    const std::string cmd = fmt::format("/usr/bin/python3 '{}/scripts/plot_runs.py' '{}' > '{}/plots.log' 2>&1",
                                        DataDir(), out_dir, out_dir);
    if (std::system(cmd.c_str()) != 0) plot_note = "Plotting failed: see plots.log.\n\n";
  }
  // report.md: a headline per driver, then one table per group of metrics
  // (a row per scenario, vehicle and driver), each metric with its unit and
  // definition under the table.
  const fs::path p = fs::path(out_dir) / "report.md";
  std::ofstream f(p);
  if (!f) throw std::runtime_error(fmt::format("cannot write {}", p.string()));
  std::vector<std::string> drivers;
  for (const SuiteRun& r : runs) {
    if (std::find(drivers.begin(), drivers.end(), r.driver) == drivers.end()) drivers.push_back(r.driver);
  }
  f << "# AutonoVi-SUMO benchmark suite\n\n| | ";
  for (const auto& d : drivers) f << DriverLabel(d) << " | ";
  f << "\n|---|";
  for (size_t k = 0; k < drivers.size(); ++k) f << "---|";
  f << "\n";
  auto headline = [&](const char* label, auto value) {
    f << "| " << label << " | ";
    for (const auto& d : drivers) f << value(sum.by_driver.at(d)) << " | ";
    f << "\n";
  };
  headline("runs", [](const SuiteSummary::DriverTotals& t) { return t.runs; });
  headline("passed", [](const SuiteSummary::DriverTotals& t) { return t.passed; });
  headline("failed (declared outcome not met)", [](const SuiteSummary::DriverTotals& t) { return t.not_passed; });
  headline("failed (no metrics: SUMO died, bad input)", [](const SuiteSummary::DriverTotals& t) { return t.no_metrics; });
  headline("collisions (geometric)", [](const SuiteSummary::DriverTotals& t) { return t.collisions; });
  headline("collisions, ego at fault", [](const SuiteSummary::DriverTotals& t) { return t.collisions_at_fault; });
  f << "\nA run passes when it meets its scenario's declared outcome (`expect` in the scenario JSON; "
       "the reasons are metrics.json `verdict`). n/a: the quantity does not apply or was not "
       "recorded (no pedestrian met, no SSM conflict, SUMO's driver has no planner).\n\n";
  f << plot_note;
  std::map<std::pair<std::string, std::string>, std::map<std::string, size_t>> rows;
  std::vector<std::pair<std::string, std::string>> order;
  for (size_t i = 0; i < runs.size(); ++i) {
    const auto key = std::make_pair(runs[i].scenario, runs[i].vehicle);
    if (!rows.count(key)) order.push_back(key);
    rows[key][runs[i].driver] = i;
  }
  for (const ReportGroup& g : kReportGroups) {
    f << "## " << g.title << "\n\n| scenario | vehicle | driver |";
    for (const ReportMetric& m : g.metrics) {
      f << " " << m.label << (m.unit[0] != '\0' ? fmt::format(" ({})", m.unit) : "") << " |";
    }
    f << "\n|---|---|---|";
    for (size_t k = 0; k < g.metrics.size(); ++k) f << "---|";
    f << "\n";
    for (const auto& key : order) {
      for (const auto& d : drivers) {
        const auto it = rows[key].find(d);
        if (it == rows[key].end()) continue;
        if (g.autonovi_only && d != "autonovi") continue;
        f << "| " << key.first << " | " << key.second << " | " << DriverLabel(d) << " |";
        for (const ReportMetric& m : g.metrics) {
          if (!read[it->second]) {
            f << " FAILED |";
            continue;
          }
          const std::string c = Cell(metrics[it->second], m.key);
          f << " " << (c.empty() ? "n/a" : c) << " |";
        }
        f << "\n";
      }
    }
    f << "\n";
    for (const ReportMetric& m : g.metrics) {
      f << "- **" << m.label << "**" << (m.unit[0] != '\0' ? fmt::format(" ({})", m.unit) : "") << ", `"
        << m.key << "`: " << m.definition << "\n";
    }
    f << "\n";
  }
  bool any_verdict = false;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (!read[i] || !read[i]->verdict || read[i]->verdict->passed) continue;
    if (!any_verdict) f << "\n## Runs that did not meet their declared outcome\n\n";
    any_verdict = true;
    std::string why;
    for (const std::string& s : read[i]->verdict->reasons) {
      if (s.rfind("failed", 0) == 0) why += (why.empty() ? "" : "; ") + s.substr(s.find(' ') + 1);
    }
    f << "- " << runs[i].scenario << " " << runs[i].vehicle << " " << runs[i].driver << ": " << why << "\n";
  }
  bool any_error = false;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (errors[i].empty()) continue;
    if (!any_error) f << "\n## Failed runs\n\n";
    any_error = true;
    f << "- " << runs[i].scenario << " " << runs[i].vehicle << " " << runs[i].driver << ": " << errors[i]
      << " (`" << runs[i].run_dir << "`)\n";
  }
  if (plots && plot_note.empty()) {
    f << "\n## Plots\n\n";
    for (const char* png : {"speed_profiles.png", "ego_paths.png", "gaps.png"}) {
      if (fs::exists(fs::path(out_dir) / png)) f << "![" << png << "](" << png << ")\n\n";
    }
    if (fs::exists(fs::path(out_dir) / "plots" / "plots.md")) {
      f << "Per-scenario plots: [plots/plots.md](plots/plots.md)\n";
    }
  }
  return sum;
}

}  // namespace autonovi::experiments
