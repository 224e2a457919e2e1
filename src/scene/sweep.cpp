#include "scene/sweep.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "scene/nearest_name.h"
#include "scene/scene_document.h"
#include "scene/scene_io.h"
#include "scene/scene_keys.h"

namespace granbox {
namespace {

using scene_detail::Locator;
using scene_detail::Section;

constexpr std::size_t kMaxCaseName = 100;
const std::vector<std::string_view> kSweepKeys = {"name",  "parameter", "values",
                                                  "names", "zip",       "case"};

std::vector<std::string> split_dotted(const std::string& dotted) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', begin);
    parts.push_back(dotted.substr(begin, dot - begin));
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  return parts;
}

// The line of `key` in `table` (its key if known, else its value).
toml::source_region where_in(const toml::table& table, std::string_view key) {
  const auto it = table.find(key);
  if (it == table.end()) return table.source();
  return it->first.source().begin.line ? it->first.source() : it->second.source();
}

// Empty when `dotted` names a value key of the scene format; otherwise why not.
std::string scene_key_problem(const std::string& dotted) {
  const std::vector<std::string> parts = split_dotted(dotted);
  std::string table_path;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const scene_detail::TableSchema* schema = nullptr;
    for (const auto& t : scene_detail::scene_schema())
      if (t.path == table_path) schema = &t;
    if (!schema) return "'" + dotted + "' is not a scene key";
    const std::string& part = parts[k];
    const bool last = k + 1 == parts.size();
    const auto has = [&](const std::vector<std::string_view>& list, std::string_view n) {
      return std::find(list.begin(), list.end(), n) != list.end();
    };
    if (last && has(schema->keys, part)) return "";
    if (!last && (has(schema->tables, part) || has(schema->tables, "*"))) {
      table_path = (table_path.empty() ? "" : table_path + ".") +
                   (has(schema->tables, part) ? part : std::string("*"));
      continue;
    }
    std::vector<std::string_view> candidates = last ? schema->keys : schema->tables;
    std::string message = "'" + dotted + "' is not a scene " + (last ? "key" : "table");
    const std::string near = scene_detail::nearest_name(part, candidates);
    if (!near.empty()) message += " (did you mean '" + near + "'?)";
    return message + "; keys: docs/scene-format.md";
  }
  return "'" + dotted + "' is not a scene key";
}

// TOML text and label of a value node.
SweepValue describe_value(const std::string& key, const toml::node& node) {
  SweepValue v;
  v.key = key;
  std::ostringstream text;
  node.visit([&](const auto& n) { text << n; });
  v.toml = text.str();
  v.label = v.toml;
  if (node.is_floating_point()) {
    v.kind = SweepValue::Kind::number;
    v.toml = scene_detail::format_number(*node.value<double>());
    v.label = scene_detail::format_plain(*node.value<double>());
  } else if (node.is_integer()) {
    v.kind = SweepValue::Kind::integer;
  } else if (node.is_boolean()) {
    v.kind = SweepValue::Kind::boolean;
  } else if (node.is_string()) {
    v.kind = SweepValue::Kind::string;
    v.label = *node.value<std::string>();
  }
  return v;
}

// Case name from the values (parameter and zip forms): "dy_d=1.25", "dx_d=5_dy_d=1.88".
std::string name_from_values(const std::vector<SweepValue>& values) {
  std::string name;
  for (const SweepValue& v : values) {
    const std::vector<std::string> parts = split_dotted(v.key);
    if (!name.empty()) name += "_";
    name += parts.back() + "=" + v.label;
  }
  for (char& c : name) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ||
                    c == '=' || c == '+' || c == '-';
    if (!ok) c = '_';
  }
  if (name.size() > kMaxCaseName) name.resize(kMaxCaseName);
  return name;
}

// Leaves of a zip table: dotted key -> array node (a quoted key may itself hold dots).
void zip_leaves(const Section& zip, const std::string& prefix,
                std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (auto&& [key, node] : *zip.table()) {
    const std::string dotted =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (node.is_table()) {
      zip_leaves(zip.sub(key.str()), dotted, out);
      continue;
    }
    out.emplace_back(dotted, &node);
  }
}

// Whether a [[sweep.case]] table sets the dotted key (as a.b = or in a [sweep.case.a] table).
bool sets_dotted(const toml::table& table, const std::string& dotted) {
  if (table.get(dotted)) return true;
  const std::size_t dot = dotted.find('.');
  if (dot == std::string::npos) return false;
  const toml::node* sub = table.get(dotted.substr(0, dot));
  return sub && sub->is_table() && sets_dotted(*sub->as_table(), dotted.substr(dot + 1));
}

// One case before it is read: where its values come from in the sweep table.
struct CasePlan {
  std::string name;
  std::size_t index = 0;       // value index (parameter, zip) or [[sweep.case]] index
  int line = 0;                // where the case is given in the file
  std::size_t case_index = 0;  // product: the [[sweep.case]] this case crosses with a value
};

// The [sweep] table, checked; what a case needs to be built.
struct SweepPlan {
  std::string series_name;
  std::string form = "scene";     // "scene", "parameter", "zip", "cases" or "product"
  std::vector<std::string> keys;  // parameter / zip: the dotted keys (zip: in key order)
  std::vector<CasePlan> cases;
};

void check_sweep_keys(const Section& s) {
  for (auto&& [key, node] : *s.table()) {
    if (std::find(kSweepKeys.begin(), kSweepKeys.end(), key.str()) != kSweepKeys.end()) continue;
    std::string message = "unknown key 'sweep." + std::string(key.str()) + "'";
    const std::string near = scene_detail::nearest_name(key.str(), kSweepKeys);
    message += near.empty() ? "; valid here: name, parameter, values, names, zip, case"
                            : "; did you mean '" + near + "'?";
    s.fail(key.str(), message);
  }
}

std::size_t array_size(const Section& s, std::string_view key, const std::string& what) {
  const toml::array* array = s.node(key)->as_array();
  if (!array)
    s.fail(key,
           "expected an array of " + what + ", got " + scene_detail::describe_type(*s.node(key)));
  if (array->empty()) s.fail(key, "must hold at least one " + what);
  return array->size();
}

SweepPlan plan_sweep(const toml::table& root, const Locator& locator) {
  SweepPlan plan;
  const toml::node* node = root.get("sweep");
  if (!node) return plan;
  if (!node->is_table())
    locator.fail("sweep", where_in(root, "sweep"),
                 "expected a table [sweep], got " + scene_detail::describe_type(*node));
  const Section s(locator, node->as_table(), "sweep");
  check_sweep_keys(s);
  s.string("name", plan.series_name);
  const bool has_parameter = s.has("parameter");
  const bool has_zip = s.has("zip");
  const bool has_cases = s.has("case");
  if ((has_parameter && has_zip) || (!has_parameter && !has_zip && !has_cases)) {
    const bool none = !has_parameter && !has_zip && !has_cases;
    s.fail_at(none ? "" : "zip", none ? "sweep" : "sweep.zip",
              "give one of sweep.parameter (with sweep.values), [sweep.zip] or [[sweep.case]], "
              "or [[sweep.case]] with one of the other two (every case crossed with every value)");
  }
  if (s.has("values") && !has_parameter) s.fail("values", "sweep.values goes with sweep.parameter");
  if (s.has("names") && has_cases)
    s.fail("names",
           "sweep.names goes with sweep.parameter or [sweep.zip] alone; each "
           "[[sweep.case]] has its own name");
  std::size_t count = 0;
  const toml::array* first_zip = nullptr;
  if (has_parameter) {
    plan.form = "parameter";
    std::string key;
    s.string("parameter", key);
    if (const std::string problem = scene_key_problem(key); !problem.empty())
      s.fail("parameter", problem);
    if (!s.has("values")) s.fail("parameter", "sweep.parameter needs sweep.values = [...]");
    count = array_size(s, "values", "values");
    plan.keys.push_back(key);
  }
  if (has_zip) {
    plan.form = "zip";
    const toml::node* zip = s.node("zip");
    if (!zip->is_table())
      s.fail("zip", "expected a table of key = [values], got " + scene_detail::describe_type(*zip));
    const Section z = s.sub("zip");
    std::vector<std::pair<std::string, const toml::node*>> leaves;
    zip_leaves(z, "", leaves);
    if (leaves.empty()) s.fail("zip", "must give at least one key = [values]");
    for (const auto& entry : leaves) {
      // Named copies, not a structured binding: the lambda below captures them (C++17 clang).
      const std::string& key = entry.first;
      const toml::node* leaf = entry.second;
      const std::string reported = "sweep.zip." + key;
      const auto fail = [&](const std::string& message) {
        locator.fail(reported, leaf->source(), message);
      };
      if (const std::string problem = scene_key_problem(key); !problem.empty()) fail(problem);
      const toml::array* values = leaf->as_array();
      if (!values)
        fail("expected an array of values, one per case, got " +
             scene_detail::describe_type(*leaf));
      if (values->empty()) fail("must hold at least one value");
      if (count && values->size() != count)
        fail("holds " + std::to_string(values->size()) + " values, but sweep.zip." +
             plan.keys.front() + " holds " + std::to_string(count) +
             "; every key of a zip gives one value per case");
      count = values->size();
      if (!first_zip) first_zip = values;
      plan.keys.push_back(key);
    }
  }
  if (has_parameter || has_zip) {
    std::vector<std::string> names;
    if (s.has("names")) {
      const std::size_t n = array_size(s, "names", "case names");
      if (n != count)
        s.fail("names",
               "holds " + std::to_string(n) + " names for " + std::to_string(count) + " cases");
      for (auto&& name : *s.node("names")->as_array()) {
        if (!name.is_string())
          s.fail("names", "expected strings, got " + scene_detail::describe_type(name));
        names.push_back(*name.value<std::string>());
      }
    }
    const toml::array& first = has_parameter ? *s.node("values")->as_array() : *first_zip;
    for (std::size_t k = 0; k < count; ++k)
      plan.cases.push_back(
          {names.empty() ? "" : names[k], k, static_cast<int>(first.get(k)->source().begin.line)});
  }
  if (has_cases) {
    const std::vector<CasePlan> values = std::move(plan.cases);
    plan.cases.clear();
    plan.form = values.empty() ? "cases" : "product";
    const toml::array* cases = s.node("case")->as_array();
    if (!cases || !cases->is_array_of_tables())
      s.fail("case", "expected [[sweep.case]] tables, one per case");
    for (std::size_t k = 0; k < cases->size(); ++k) {
      const toml::table& table = *cases->get(k)->as_table();
      const toml::node* name = table.get("name");
      if (!name)
        locator.fail("sweep.case.name", table.source(),
                     "case " + std::to_string(k + 1) +
                         " has no name; each [[sweep.case]] needs name = \"...\"");
      if (!name->is_string())
        locator.fail("sweep.case.name", name->source(),
                     "expected a string, got " + scene_detail::describe_type(*name));
      const int line = static_cast<int>(name->source().begin.line);
      if (values.empty()) {
        plan.cases.push_back({*name->value<std::string>(), k, line});
        continue;
      }
      // The product: this case with each value, named "<case>_<key>=<value>" (filled in
      // once the values are known) unless the value part is empty.
      for (const std::string& key : plan.keys)
        if (sets_dotted(table, key))
          locator.fail("sweep.case." + key, table.source(),
                       "case '" + *name->value<std::string>() + "' sets " + key + ", which sweep." +
                           (has_zip ? "zip" : "parameter") +
                           " sweeps over every case; set it in one place");
      for (const CasePlan& v : values)
        plan.cases.push_back({*name->value<std::string>(), v.index, line, k});
    }
  }
  return plan;
}

// Moves the values of case `plan` out of the sweep table into a partial scene.
toml::table case_overlay(toml::table& sweep, const SweepPlan& series, const CasePlan& plan,
                         std::vector<SweepValue>& values) {
  toml::table overlay;
  const auto put = [&](const std::string& dotted, toml::node&& node) {
    values.push_back(describe_value(dotted, node));
    const std::vector<std::string> parts = split_dotted(dotted);
    toml::table* table = &overlay;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      if (!table->get(parts[k])) table->insert(parts[k], toml::table{});
      table = table->get(parts[k])->as_table();
    }
    std::move(node).visit([&](auto&& value) {
      table->insert_or_assign(parts.back(), std::forward<decltype(value)>(value));
    });
  };
  if (series.form == "product") {
    // The case's own values first, then the swept value over them (they never share a key).
    CasePlan as_case = plan;
    as_case.index = plan.case_index;
    SweepPlan cases = series;
    cases.form = "cases";
    toml::table own = case_overlay(sweep, cases, as_case, values);
    SweepPlan swept = series;
    swept.form = sweep.get("zip") ? "zip" : "parameter";
    std::vector<SweepValue> value_part;
    toml::table value = case_overlay(sweep, swept, plan, value_part);
    scene_detail::merge(own, value);
    values.insert(values.end(), value_part.begin(), value_part.end());
    return own;
  }
  if (series.form == "parameter") {
    put(series.keys.front(), std::move(*sweep.get("values")->as_array()->get(plan.index)));
  } else if (series.form == "zip") {
    for (const std::string& key : series.keys) {
      // Walk the zip table the way zip_leaves split the key (a quoted key may hold dots).
      toml::node* node = sweep.get("zip");
      std::string rest = key;
      while (node && node->is_table()) {
        toml::table& t = *node->as_table();
        if (toml::node* whole = t.get(rest); whole && !whole->is_table()) {
          node = whole;
          break;
        }
        const std::size_t dot = rest.find('.');
        node = t.get(rest.substr(0, dot));
        rest = dot == std::string::npos ? "" : rest.substr(dot + 1);
      }
      put(key, std::move(*node->as_array()->get(plan.index)));
    }
  } else if (series.form == "cases") {
    toml::table& table = *sweep.get("case")->as_array()->get(plan.index)->as_table();
    table.erase("name");
    const std::function<void(const toml::table&, const std::string&)> list =
        [&](const toml::table& t, const std::string& prefix) {
          for (auto&& [k, n] : t) {
            const std::string dotted =
                prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
            if (n.is_table())
              list(*n.as_table(), dotted);
            else
              values.push_back(describe_value(dotted, n));
          }
        };
    list(table, "");
    overlay = std::move(table);
  }
  return overlay;
}

}  // namespace

bool is_valid_case_name(const std::string& name) {
  if (name.empty() || name.size() > kMaxCaseName || name == "logs" || name == "report")
    return false;
  if (name.front() == '.' || name.front() == '-') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '=' ||
           c == '+' || c == '-';
  });
}

Series read_series_string(const std::string& text, const std::string& source_name,
                          const std::vector<std::string>& overrides) {
  const Locator locator(source_name);
  for (const std::string& o : overrides) {
    if (o.rfind("sweep", 0) == 0 && (o.size() == 5 || o[5] == '.' || o[5] == '=' || o[5] == ' '))
      locator.fail(
          "sweep", 0,
          "--set '" + o + "': --set cannot change the [sweep] table; edit the series file");
  }
  const toml::table probe = scene_detail::parse_document(text, locator);
  const SweepPlan plan = plan_sweep(probe, locator);
  Series series;
  series.source_path = source_name;
  series.form = plan.form;
  const std::vector<CasePlan> cases =
      plan.cases.empty() ? std::vector<CasePlan>{{"", 0, 0}} : plan.cases;
  std::set<std::string> seen;
  for (const CasePlan& c : cases) {
    // Each case reads a fresh parse of the file, so every value keeps its file line.
    toml::table root = scene_detail::parse_document(text, locator);
    SweepCase sweep_case;
    if (toml::node* sweep = root.get("sweep")) {
      toml::table sweep_table = std::move(*sweep->as_table());
      root.erase("sweep");
      toml::table overlay = case_overlay(sweep_table, plan, c, sweep_case.values);
      scene_detail::merge(root, overlay);
    }
    sweep_case.name =
        c.name.empty() && plan.form != "scene" ? name_from_values(sweep_case.values) : c.name;
    if (plan.form == "product")
      sweep_case.name =
          c.name + "_" +
          name_from_values({sweep_case.values.end() - std::ptrdiff_t(plan.keys.size()),
                            sweep_case.values.end()});
    const std::string label = sweep_case.name.empty() ? "" : "case '" + sweep_case.name + "': ";
    try {
      sweep_case.scene = scene_detail::scene_from_document(root, locator, source_name, overrides);
    } catch (const InputError& e) {
      if (label.empty()) throw;
      throw InputError(e.file(), e.line(), e.key(), label + e.message());
    }
    if (plan.form == "scene") sweep_case.name = sweep_case.scene.name;
    const std::string where = plan.form == "cases" || plan.form == "product" ? "sweep.case.name"
                              : plan.form == "scene"                         ? "name"
                                                                             : "sweep.names";
    if (!is_valid_case_name(sweep_case.name))
      locator.fail(where, c.line,
                   "case name '" + sweep_case.name +
                       "' cannot name a run directory: use 1-100 "
                       "characters of A-Z a-z 0-9 . _ = + -, not starting with '.' or '-', and not "
                       "'logs' or 'report'");
    if (!seen.insert(sweep_case.name).second)
      locator.fail(
          where, c.line,
          "two cases are named '" + sweep_case.name + "'; case names must be unique" +
              (plan.form == "parameter" || plan.form == "zip" ? " (give sweep.names = [...])"
                                                              : ""));
    series.cases.push_back(std::move(sweep_case));
  }
  series.name = !plan.series_name.empty() ? plan.series_name : series.cases.front().scene.name;
  if (!is_valid_case_name(series.name))
    locator.fail(
        "sweep.name", 0,
        "series name '" + series.name + "' cannot name a directory: use A-Z a-z 0-9 . _ = + -");
  return series;
}

Series read_series_file(const std::string& path, const std::vector<std::string>& overrides) {
  return read_series_string(read_scene_text(path, "series"), path, overrides);
}

}  // namespace granbox
