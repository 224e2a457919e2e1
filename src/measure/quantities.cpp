#include "measure/quantities.h"

#include <stdexcept>

#include "measure/measures.h"

namespace granbox {
namespace {

using Scope = QuantityGroup::Scope;

bool with_contacts(const SampleRecord& r) { return r.has_contacts; }
bool with_cavity(const SampleRecord& r) { return r.has_cavity; }

const NetworkStats& net(const SampleRecord& r, std::size_t region) { return r.network[region]; }

}  // namespace

const std::vector<QuantityGroup>& quantity_groups() {
  static const std::vector<QuantityGroup> groups = {
      {"network", Scope::per_region, with_contacts,
       "the contact network of the whole cell, the fixed and the moving region of interest"},
      {"chains", Scope::cell, with_contacts, "force chains: load-bearing and dissipative contacts"},
      {"cavity", Scope::per_intruder, with_cavity,
       "the cavity behind each intruder and the packing ahead of it"},
  };
  return groups;
}

const std::vector<Quantity>& sample_quantities() {
  static const std::vector<Quantity> rows = {
      {"network", "particles", "particles", "1", "bodies with centre in the region",
       [](const SampleRecord& r, std::size_t k) { return double(net(r, k).particles); }},
      {"network", "Z", "Z", "1", "coordination number: contacts per particle",
       [](const SampleRecord& r, std::size_t k) { return net(r, k).coordination; }},
      {"network", "N", "N", "1",
       "non-rattlers: particles left when those with fewer than 2 contacts are removed, to a fixed "
       "point",
       [](const SampleRecord& r, std::size_t k) { return double(net(r, k).non_rattlers); }},
      {"network", "rattlers", "", "1", "particles - non-rattlers",
       [](const SampleRecord& r, std::size_t k) { return double(net(r, k).rattlers); }},
      {"network", "Z_nr", "Z_nr", "1", "Z over the non-rattlers, their contacts among them",
       [](const SampleRecord& r, std::size_t k) { return net(r, k).coordination_nr; }},
      {"network", "R11", "", "1", "fabric tensor `<n n>` of the non-rattler contacts, xx",
       [](const SampleRecord& r, std::size_t k) { return net(r, k).r11; }},
      {"network", "R12", "", "1", "fabric tensor, xy",
       [](const SampleRecord& r, std::size_t k) { return net(r, k).r12; }},
      {"network", "R22", "", "1", "fabric tensor, yy",
       [](const SampleRecord& r, std::size_t k) { return net(r, k).r22; }},
      {"network", "rho", "rho", "1",
       "fabric anisotropy: the difference of the tensor's eigenvalues",
       [](const SampleRecord& r, std::size_t k) { return net(r, k).anisotropy; }},
      {"chains", "contacts", "", "1", "all contacts",
       [](const SampleRecord& r, std::size_t) { return double(r.chains.contacts); }},
      {"chains", "load_bearing", "load_bearing", "1", "contacts with |f| above the mean",
       [](const SampleRecord& r, std::size_t) { return double(r.chains.load_bearing); }},
      {"chains", "dissipative", "dissipative", "1", "the other contacts",
       [](const SampleRecord& r, std::size_t) { return double(r.chains.dissipative); }},
      {"chains", "mean_force_N", "mean_force_N", "N", "mean contact force |f|",
       [](const SampleRecord& r, std::size_t) { return r.chains.mean_force; }},
      {"chains", "load_bearing_force_fraction", "load_bearing_force_fraction", "1",
       "share of sum |f| carried by the load-bearing contacts",
       [](const SampleRecord& r, std::size_t) { return r.chains.load_bearing_force_fraction; }},
      {"chains", "dissipative_force_fraction", "", "1", "1 - the above (0 without force)",
       [](const SampleRecord& r, std::size_t) { return r.chains.dissipative_force_fraction; }},
      {"chains", "intruders_connected", "intruders_connected_fraction", "1",
       "1 when every intruder is in one load-bearing cluster (the summary: share of samples)",
       [](const SampleRecord& r, std::size_t) { return double(r.chains.intruders_connected); }},
      {"chains", "lb_to_left", "lb_to_left_fraction", "1",
       "1 when an intruder shares a load-bearing cluster with the left wall",
       [](const SampleRecord& r, std::size_t) { return double(r.chains.intruder_to_wall[0]); }},
      {"chains", "lb_to_right", "lb_to_right_fraction", "1", "... with the right (far) wall",
       [](const SampleRecord& r, std::size_t) { return double(r.chains.intruder_to_wall[1]); }},
      {"chains", "lb_to_bottom", "lb_to_bottom_fraction", "1", "... with the bottom wall",
       [](const SampleRecord& r, std::size_t) { return double(r.chains.intruder_to_wall[2]); }},
      {"chains", "lb_to_top", "lb_to_top_fraction", "1", "... with the top wall",
       [](const SampleRecord& r, std::size_t) { return double(r.chains.intruder_to_wall[3]); }},
      {"cavity", "cavity_area_m2", "cavity_area_m2", "m^2",
       "accessible free area behind the intruder",
       [](const SampleRecord& r, std::size_t k) { return r.cavities[k].cavity_area; }},
      {"cavity", "front_phi", "front_phi", "1", "grain area fraction ahead of the intruder",
       [](const SampleRecord& r, std::size_t k) { return r.cavities[k].front_packing_fraction; }},
  };
  return rows;
}

const QuantityGroup& quantity_group(std::string_view name) {
  for (const QuantityGroup& g : quantity_groups())
    if (g.name == name) return g;
  throw std::out_of_range("no quantity group '" + std::string(name) + "'");
}

const Quantity& summary_quantity(std::string_view group, std::string_view summary) {
  for (const Quantity& q : sample_quantities())
    if (q.group == group && q.summary == summary && !summary.empty()) return q;
  throw std::out_of_range("no summary quantity '" + std::string(group) + "." +
                          std::string(summary) + "'");
}

std::vector<std::string> summary_path(const Quantity& q, const std::string& where) {
  std::vector<std::string> path = {"measures", std::string(q.group)};
  if (quantity_group(q.group).scope != Scope::cell) path.push_back(where);
  path.emplace_back(q.summary);
  return path;
}

namespace {

std::string_view scope_name(Scope s) {
  switch (s) {
    case Scope::cell:
      return "cell";
    case Scope::per_region:
      return "per_region";
    case Scope::per_intruder:
      return "per_intruder";
  }
  return "";
}

// A table cell's text: '|' would end the cell.
std::string escaped(std::string_view text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string column_text(const QuantityGroup& g, const Quantity& q) {
  switch (g.scope) {
    case Scope::cell:
      return std::string(q.column);
    case Scope::per_region:
      return "<r>_" + std::string(q.column);
    case Scope::per_intruder:
      return "<role>_" + std::string(q.column);
  }
  return "";
}

std::string summary_text(const QuantityGroup& g, const Quantity& q) {
  if (q.summary.empty()) return "-";
  std::string path = "measures." + std::string(g.name) + ".";
  if (g.scope == Scope::per_region) path += "<region>.";
  if (g.scope == Scope::per_intruder) path += "<role>.";
  return "`" + path + std::string(q.summary) + "`";
}

}  // namespace

nlohmann::json quantities_json() {
  nlohmann::json j;
  j["about"] = "generated from src/measure/quantities.cpp (granbox quantities --json); do not edit";
  j["regions"] = {
      {"names", std::vector<std::string>(std::begin(kRegionNames), std::end(kRegionNames))},
      {"prefixes",
       std::vector<std::string>(std::begin(kRegionPrefixes), std::end(kRegionPrefixes))}};
  for (const QuantityGroup& g : quantity_groups()) {
    nlohmann::json group = {
        {"scope", scope_name(g.scope)}, {"csv", std::string(g.name) + ".csv"}, {"about", g.about}};
    for (const Quantity& q : sample_quantities()) {
      if (q.group != g.name) continue;
      group["quantities"].push_back(
          {{"column", q.column}, {"summary", q.summary}, {"unit", q.unit}, {"about", q.about}});
    }
    j["groups"][std::string(g.name)] = group;
  }
  return j;
}

std::string quantities_markdown(const std::vector<std::string>& groups) {
  std::string out = "| file | column | summary.json | unit | what |\n|---|---|---|---|---|\n";
  for (const std::string& name : groups) {
    const QuantityGroup* group = nullptr;
    for (const QuantityGroup& g : quantity_groups())
      if (g.name == name) group = &g;
    if (!group) throw std::invalid_argument("no quantity group '" + name + "'");
    for (const Quantity& q : sample_quantities())
      if (q.group == name)
        out += "| " + name + ".csv | `" + column_text(*group, q) + "` | " +
               summary_text(*group, q) + " | " + std::string(q.unit) + " | " + escaped(q.about) +
               " |\n";
  }
  return out;
}

}  // namespace granbox
