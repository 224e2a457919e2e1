#include "compare/compare.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "measure/quantities.h"

namespace granbox {
namespace {

using nlohmann::json;

// A time average {mean, stderr} at a path of summary.json, if present.
struct Stat {
  bool found = false;
  double mean = 0.0;
  double stderr_ = -1.0;
};

const json* at_path(const json& j, const std::vector<std::string>& path) {
  const json* node = &j;
  for (const std::string& key : path) {
    if (!node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
  }
  return node;
}

Stat stat_at(const json& j, const std::vector<std::string>& path) {
  Stat s;
  const json* node = at_path(j, path);
  if (!node || !node->is_object() || !node->contains("mean") || !(*node)["mean"].is_number())
    return s;
  s.found = true;
  s.mean = (*node)["mean"].get<double>();
  if (node->contains("stderr") && (*node)["stderr"].is_number())
    s.stderr_ = (*node)["stderr"].get<double>();
  return s;
}

// The time average of a measured quantity (measure/quantities.h) in a summary; `where` is its
// region or intruder role.
Stat measured(const json& j, std::string_view group, std::string_view key,
              const std::string& where = "") {
  return stat_at(j, summary_path(summary_quantity(group, key), where));
}

// A measured quantity's unit as the comparison prints it ("" for a pure number).
std::string unit_of(std::string_view group, std::string_view key) {
  const std::string_view unit = summary_quantity(group, key).unit;
  return unit == "1" ? "" : std::string(unit);
}

double number_at(const json& j, const std::vector<std::string>& path, double fallback) {
  const json* node = at_path(j, path);
  return node && node->is_number() ? node->get<double>() : fallback;
}

class Builder {
 public:
  Builder(Comparison& c, double noise) : c_(c), noise_(noise) {}
  void add(const std::string& name, const std::string& unit, double test, double reference,
           double tolerance, bool absolute, double test_se = -1, double ref_se = -1) {
    ComparedQuantity q;
    q.name = name;
    q.unit = unit;
    q.test = test;
    q.reference = reference;
    q.test_stderr = test_se;
    q.reference_stderr = ref_se;
    q.absolute = absolute;
    q.tolerance = tolerance;
    if (absolute)
      q.difference = test - reference;
    else
      q.difference =
          reference != 0 ? (test - reference) / std::abs(reference) : (test == 0 ? 0.0 : INFINITY);
    q.judged = tolerance >= 0 && std::isfinite(test) && std::isfinite(reference);
    const double noise =
        test_se >= 0 && ref_se >= 0 ? noise_ * std::sqrt(test_se * test_se + ref_se * ref_se) : 0.0;
    q.allowed = (absolute ? tolerance : tolerance * std::abs(reference)) + noise;
    q.agrees = !q.judged || std::abs(test - reference) <= q.allowed;
    if (q.judged && !q.agrees) {
      std::ostringstream o;
      o.precision(4);
      o << name << ": box2d " << test << " vs dem " << reference << (unit.empty() ? "" : " ")
        << unit << " (";
      if (absolute)
        o << (q.difference >= 0 ? "+" : "") << q.difference << ", tolerance " << tolerance << ")";
      else
        o << (q.difference >= 0 ? "+" : "") << 100 * q.difference << " %, tolerance "
          << 100 * tolerance << " %, allowed with the noise "
          << 100 * q.allowed / std::abs(reference) << " %)";
      c_.disagreements.push_back(o.str());
    }
    c_.quantities.push_back(q);
  }
  void add_stat(const std::string& name, const std::string& unit, const Stat& t, const Stat& r,
                double tolerance, bool absolute) {
    if (!t.found || !r.found) return;
    add(name, unit, t.mean, r.mean, tolerance, absolute, t.stderr_, r.stderr_);
  }

 private:
  Comparison& c_;
  double noise_;  // standard errors allowed beyond the tolerance
};

// Load-bearing contacts / all contacts, from the chain counts' time averages.
Stat load_bearing_share(const json& s) {
  const Stat lb = measured(s, "chains", "load_bearing");
  const Stat dis = measured(s, "chains", "dissipative");
  Stat out;
  if (!lb.found || !dis.found || lb.mean + dis.mean <= 0) return out;
  out.found = true;
  out.mean = lb.mean / (lb.mean + dis.mean);
  return out;
}

std::string status_of(const EngineRun& run) {
  if (!run.summary.is_object()) return "no summary (exit " + std::to_string(run.exit_code) + ")";
  return run.summary.value("status", std::string("?"));
}

// A thrust-driven run (summary.json "driving_mode").
bool thrust_driven(const json& s) {
  const json* mode = at_path(s, {"driving_mode"});
  return mode && mode->is_string() && mode->get<std::string>() == "thrust";
}

std::string format(double v) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

Comparison compare_runs(const EngineRun& test, const EngineRun& reference, const CompareSpec& tol) {
  Comparison c;
  c.complete = test.summary.is_object() && reference.summary.is_object() &&
               status_of(test) == "completed" && status_of(reference) == "completed";
  if (!test.summary.is_object() || !reference.summary.is_object()) {
    c.verdict = "incomplete";
    return c;
  }
  const json& t = test.summary;
  const json& r = reference.summary;
  Builder b(c, tol.noise);

  // Drag: the per-step time average of each intruder (summary "intruder"), and the group.
  const json empty = json::array();
  const json& ti = t.contains("intruder") ? t["intruder"] : empty;
  const json& ri = r.contains("intruder") ? r["intruder"] : empty;
  for (std::size_t k = 0; k < ti.size() && k < ri.size(); ++k)
    b.add("drag, intruder " + std::to_string(k), "N", ti[k].value("drag_mean_N", NAN),
          ri[k].value("drag_mean_N", NAN), tol.drag, false, ti[k].value("drag_stderr_N", -1.0),
          ri[k].value("drag_stderr_N", -1.0));
  if (ti.size() > 1)
    b.add("drag, mean over intruders", "N", number_at(t, {"drag_mean_over_intruders_N"}, NAN),
          number_at(r, {"drag_mean_over_intruders_N"}, NAN), tol.drag, false,
          number_at(t, {"drag_mean_over_intruders_stderr_N"}, -1),
          number_at(r, {"drag_mean_over_intruders_stderr_N"}, -1));

  for (const std::string region : {"cell", "moving_roi"}) {
    const std::string where = region == "cell" ? ", cell" : ", moving ROI";
    b.add_stat("Z" + where, unit_of("network", "Z"), measured(t, "network", "Z", region),
               measured(r, "network", "Z", region), tol.coordination, false);
    b.add_stat("N" + where, unit_of("network", "N"), measured(t, "network", "N", region),
               measured(r, "network", "N", region), tol.non_rattlers, false);
    b.add_stat("rho" + where, unit_of("network", "rho"), measured(t, "network", "rho", region),
               measured(r, "network", "rho", region), tol.anisotropy, true);
  }
  b.add_stat("load-bearing share of contacts", "", load_bearing_share(t), load_bearing_share(r),
             tol.load_bearing, false);
  if (const json* cavities = at_path(t, {"measures", "cavity"}); cavities && cavities->is_object())
    for (const auto& [role, value] : cavities->items())
      b.add_stat("cavity area, " + role, unit_of("cavity", "cavity_area_m2"),
                 measured(t, "cavity", "cavity_area_m2", role),
                 measured(r, "cavity", "cavity_area_m2", role), tol.cavity_area, false);

  // Final state: positions (reported), separations and pattern (judged).
  for (std::size_t k = 0; k < ti.size() && k < ri.size(); ++k) {
    const std::string who = "final x, intruder " + std::to_string(k);
    b.add(who, "m", ti[k].value("final_x_m", NAN), ri[k].value("final_x_m", NAN), -1, true);
    b.add("final y, intruder " + std::to_string(k), "m", ti[k].value("final_y_m", NAN),
          ri[k].value("final_y_m", NAN), -1, true);
  }
  const json* tp = at_path(t, {"measures", "trajectories", "pairs"});
  const json* rp = at_path(r, {"measures", "trajectories", "pairs"});
  if (tp && rp && tp->is_array() && rp->is_array())
    for (std::size_t k = 0; k < tp->size() && k < rp->size(); ++k) {
      const json& a = (*tp)[k];
      const json& d = (*rp)[k];
      const std::string pair = a.value("name", std::to_string(k));
      b.add("final distance, " + pair, "m", a.value("final_distance_m", NAN),
            d.value("final_distance_m", NAN), tol.separation, false);
      b.add("final |dy|, " + pair, "m", std::abs(a.value("final_dy_m", NAN)),
            std::abs(d.value("final_dy_m", NAN)), -1, true);
    }
  const json* tpat = at_path(t, {"measures", "pattern"});
  const json* rpat = at_path(r, {"measures", "pattern"});
  if (tpat && rpat && tpat->is_string() && rpat->is_string()) {
    c.test_pattern = tpat->get<std::string>();
    c.reference_pattern = rpat->get<std::string>();
    c.pattern_judged = tol.pattern && ti.size() > 1;
    c.pattern_agrees = !c.pattern_judged || c.test_pattern == c.reference_pattern;
    if (!c.pattern_agrees)
      c.disagreements.push_back("pattern: box2d " + c.test_pattern + " vs dem " +
                                c.reference_pattern);
  }
  const std::string t_end = t.value("end_reason", std::string());
  const std::string r_end = r.value("end_reason", std::string());
  b.add("simulated time to the end (" + t_end + " / " + r_end + ")", "s",
        number_at(t, {"simulated_time_s"}, NAN), number_at(r, {"simulated_time_s"}, NAN),
        t_end == "duration" && r_end == "duration" ? -1 : tol.end_time, false);
  if (t_end != r_end)
    c.disagreements.push_back("end condition: box2d " + t_end + " vs dem " + r_end);

  // What the numbers cannot say.
  c.notes.push_back(
      "Z and N count touching contacts: box2d's rigid contacts touch within Box2D's slop "
      "(5 um), dem's soft contacts when they overlap at all; a contact carrying almost no load "
      "can be counted by one engine and not the other (docs/compare.md).");
  if (t.contains("measures") && thrust_driven(t))
    c.notes.push_back(
        "thrust: box2d's rigid contacts do not reproduce the dem reference's transit and "
        "contact numbers (docs/compare.md, \"What rigid contacts cannot reproduce\", gives "
        "what the compare suite measured); judge transit times and Z under thrust on dem.");
  if (!c.complete)
    c.verdict = "incomplete";
  else
    c.verdict = c.disagreements.empty() ? "agree" : "disagree";
  return c;
}

json comparison_json(const Comparison& c, const EngineRun& test, const EngineRun& reference) {
  json j;
  j["verdict"] = c.verdict;
  j["disagreements"] = c.disagreements;
  j["notes"] = c.notes;
  json runs = json::object();
  for (const EngineRun* run : {&test, &reference}) {
    json e;
    e["directory"] = run->directory;
    e["status"] = status_of(*run);
    e["exit_code"] = run->exit_code;
    e["cpu_s"] = run->cpu_s;
    if (run->summary.is_object()) {
      e["end_reason"] = run->summary.value("end_reason", std::string());
      e["wall_time_s"] = run->summary.value("wall_time_s", 0.0);
      e["simulated_time_s"] = run->summary.value("simulated_time_s", 0.0);
      e["steps"] = run->summary.value("steps", 0);
      e["dt_s"] = run->summary.value("dt_s", 0.0);
      const double sim = run->summary.value("simulated_time_s", 0.0);
      e["cpu_s_per_simulated_s"] = sim > 0 ? run->cpu_s / sim : 0.0;
    }
    runs[run->engine] = e;
  }
  j["runs"] = runs;
  const double ts = runs[test.engine].value("cpu_s_per_simulated_s", 0.0);
  const double rs = runs[reference.engine].value("cpu_s_per_simulated_s", 0.0);
  j["cpu_ratio_reference_over_test"] = ts > 0 ? rs / ts : 0.0;
  json q = json::array();
  for (const ComparedQuantity& x : c.quantities)
    q.push_back({{"name", x.name},
                 {"unit", x.unit},
                 {test.engine, x.test},
                 {reference.engine, x.reference},
                 {test.engine + "_stderr", x.test_stderr},
                 {reference.engine + "_stderr", x.reference_stderr},
                 {x.absolute ? "difference" : "relative_difference", x.difference},
                 {"tolerance", x.tolerance},
                 {"allowed_difference", x.allowed},
                 {"judged", x.judged},
                 {"agrees", x.agrees}});
  j["quantities"] = q;
  j["pattern"] = {{test.engine, c.test_pattern},
                  {reference.engine, c.reference_pattern},
                  {"judged", c.pattern_judged},
                  {"agrees", c.pattern_agrees}};
  return j;
}

std::string comparison_markdown(const Comparison& c, const EngineRun& test,
                                const EngineRun& reference, const std::string& scene_name) {
  std::ostringstream o;
  o << "# granbox compare: " << scene_name << "\n\n";
  o << "| engine | status | end | simulated s | steps | wall s | CPU s | CPU s per simulated s |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const EngineRun* run : {&test, &reference}) {
    const json& s = run->summary;
    const bool has = s.is_object();
    const double sim = has ? s.value("simulated_time_s", 0.0) : 0.0;
    o << "| " << run->engine << " | " << status_of(*run) << " | "
      << (has ? s.value("end_reason", std::string()) : "") << " | " << format(sim) << " | "
      << (has ? s.value("steps", 0) : 0) << " | " << format(has ? s.value("wall_time_s", 0.0) : NAN)
      << " | " << format(run->cpu_s) << " | " << format(sim > 0 ? run->cpu_s / sim : NAN) << " |\n";
  }
  o << "\n| quantity | box2d | dem | difference | tolerance | allowed (+ noise) | |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const ComparedQuantity& q : c.quantities) {
    const auto with_se = [&](double v, double se) {
      std::string s = format(v);
      if (se >= 0) s += " +- " + format(se);
      return s + (q.unit.empty() ? "" : " " + q.unit);
    };
    std::string diff, tol;
    if (q.absolute) {
      diff = (q.difference >= 0 ? "+" : "") + format(q.difference);
      tol = q.tolerance >= 0 ? format(q.tolerance) : "-";
    } else {
      diff = std::isfinite(q.difference)
                 ? (q.difference >= 0 ? "+" : "") + format(100 * q.difference) + " %"
                 : "-";
      tol = q.tolerance >= 0 ? format(100 * q.tolerance) + " %" : "-";
    }
    std::string allowed = "-";
    if (q.judged)
      allowed =
          q.absolute
              ? format(q.allowed)
              : (q.reference != 0 ? format(100 * q.allowed / std::abs(q.reference)) + " %" : "-");
    o << "| " << q.name << " | " << with_se(q.test, q.test_stderr) << " | "
      << with_se(q.reference, q.reference_stderr) << " | " << diff << " | " << tol << " | "
      << allowed << " | " << (!q.judged ? "" : (q.agrees ? "ok" : "**DISAGREE**")) << " |\n";
  }
  if (!c.test_pattern.empty())
    o << "| pattern | " << c.test_pattern << " | " << c.reference_pattern << " | | | "
      << (c.pattern_judged ? "same" : "-") << " | "
      << (!c.pattern_judged ? "" : (c.pattern_agrees ? "ok" : "**DISAGREE**")) << " |\n";
  o << "\n**Verdict: " << c.verdict << "**";
  if (!c.disagreements.empty()) {
    o << " (" << c.disagreements.size() << ")\n\n";
    for (const std::string& d : c.disagreements) o << "- " << d << "\n";
  } else {
    o << "\n";
  }
  if (!c.notes.empty()) {
    o << "\nNotes:\n";
    for (const std::string& n : c.notes) o << "- " << n << "\n";
  }
  return o.str();
}

}  // namespace granbox
