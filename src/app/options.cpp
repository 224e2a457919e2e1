#include "app/options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/number_text.h"

namespace granbox {
namespace {

constexpr double kForever = 1e15;  // s: more than any run

const OptionRow* find_row(std::string_view verb, const std::string& names) {
  const std::string name =
      names.substr(names.rfind(',') == std::string::npos ? 0 : names.rfind(',') + 1);
  for (const OptionRow& r : option_rows())
    if (r.verb == verb && r.name == name) return &r;
  throw std::logic_error("no option row for " + std::string(verb) + " " + name);
}

std::string range_text(const OptionRow& r) {
  const std::string lo = format_plain(r.min), hi = format_plain(r.max);
  if (r.type == "integer")
    return std::to_string(static_cast<long long>(r.min)) + " to " +
           std::to_string(static_cast<long long>(r.max));
  return std::string(r.min_open ? "> " : ">= ") + lo + (r.max < kForever ? ", <= " + hi : "");
}

// The row's check, as CLI11 runs it on the given text (after the type conversion).
CLI::Validator checker(const OptionRow& r) {
  return CLI::Validator(
      [row = r](std::string& text) -> std::string {
        double v = 0;
        try {
          std::size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) throw std::invalid_argument(text);
        } catch (const std::exception&) {
          return "'" + text + "' is not a number; allowed: " + range_text(row);
        }
        const bool integer_ok = row.type != "integer" || v == std::floor(v);
        const bool low_ok = row.min_open ? v > row.min : v >= row.min;
        if (!std::isfinite(v) || !integer_ok || !low_ok || v > row.max)
          return "value " + text + " is out of range; allowed: " + range_text(row);
        return "";
      },
      range_text(r));
}

template <class T>
CLI::Option* add(CLI::App* command, std::string_view verb, const std::string& names, T& target) {
  const OptionRow& r = *find_row(verb, names);
  return command->add_option(names, target, std::string(r.help))->check(checker(r));
}

}  // namespace

const std::vector<OptionRow>& option_rows() {
  static const std::vector<OptionRow> rows = {
      {"run", "--duration", "seconds", 0, kForever, true,
       "with --resume: run on to T s of simulated time, longer than the run's run.duration "
       "(also continues a run that completed by its duration)"},
      {"compare", "--jobs", "integer", 1, 2, false,
       "2: both engines at once, dem on one thread (default); 1: one after the other"},
      {"compare", "--frames", "integer", 0, 1000, false,
       "side-by-side frames of the two engines (default 4; 0: none)"},
      {"render", "--every", "seconds", 0, kForever, true,
       "simulated seconds between frames (default: the scene's output.frames_interval, else "
       "its sample interval)"},
      {"sweep", "--jobs", "integer", 1, 4096, false,
       "worker processes (default: cores / run.threads)"},
      {"sweep", "--slurm-max-running", "integer", 1, 1000000, false,
       "--emit slurm: at most this many tasks at once (default: no limit)"},
      {"sweep-case", "--index", "integer", 1, 1e9, false,
       "case by 1-based index (Slurm array task id)"},
  };
  return rows;
}

CLI::Option* add_checked_option(CLI::App* command, std::string_view verb, const std::string& names,
                                int& target) {
  return add(command, verb, names, target);
}

CLI::Option* add_checked_option(CLI::App* command, std::string_view verb, const std::string& names,
                                double& target) {
  return add(command, verb, names, target);
}

std::string options_markdown(const std::vector<std::string>& verbs) {
  std::ostringstream out;
  out << "| command | option | type | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const OptionRow& r : option_rows()) {
    bool wanted = verbs.empty();
    for (const std::string& v : verbs) wanted = wanted || v == r.verb;
    if (!wanted) continue;
    out << "| `" << r.verb << "` | `" << r.name << "` | " << r.type << " | " << range_text(r)
        << " | " << r.help << " |\n";
  }
  return out.str();
}

}  // namespace granbox
