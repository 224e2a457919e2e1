#pragma once
// One row per measured quantity of a sample: its name, unit, meaning, the CSV column it is
// written to and, for a time average, its summary.json entry. The tables (network.csv,
// chains.csv, cavity.csv), summary["measures"], `granbox compare`, the Python report
// (python/granbox_report/quantities.json, generated) and the tables of docs/measurements.md
// are all made from these rows. Recipe: ARCHITECTURE.md, "Add a measured quantity".
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace granbox {

struct SampleRecord;

// A group of quantities: one CSV file and one object of summary["measures"].
struct QuantityGroup {
  std::string_view name;  // "network": network.csv, summary measures.network
  enum class Scope {
    cell,         // one value per sample: column NAME, summary measures.GROUP.KEY
    per_region,   // per region (cell, roi, moving_roi): column PREFIX_NAME (cell_, roi_,
                  // mroi_), summary measures.GROUP.REGION.KEY
    per_intruder  // per intruder role: column ROLE_NAME, summary measures.GROUP.ROLE.KEY
  } scope;
  bool (*valid)(const SampleRecord&);  // the samples that hold this group's values
  std::string_view about;              // one line (docs)
};

struct Quantity {
  std::string_view group;    // QuantityGroup name
  std::string_view column;   // CSV column (before the region or role prefix)
  std::string_view summary;  // summary key of its time average; "": the CSV only
  std::string_view unit;     // SI unit, "1" for a ratio or a count
  std::string_view about;    // what it is (docs)
  double (*value)(const SampleRecord&, std::size_t index);  // index: region or intruder
};

const std::vector<QuantityGroup>& quantity_groups();
const std::vector<Quantity>& sample_quantities();  // in CSV column order within each group

const QuantityGroup& quantity_group(std::string_view name);  // throws std::out_of_range
// The quantity of `group` whose summary key is `summary`; throws std::out_of_range.
const Quantity& summary_quantity(std::string_view group, std::string_view summary);

// The regions of per_region groups: summary names and CSV column prefixes.
inline constexpr std::string_view kRegionNames[3] = {"cell", "roi", "moving_roi"};
inline constexpr std::string_view kRegionPrefixes[3] = {"cell", "roi", "mroi"};

// Where a quantity's time average lies in summary.json, e.g. {"measures", "network",
// "moving_roi", "Z"}; `where` is the region or role name ("" for a cell-scope group).
std::vector<std::string> summary_path(const Quantity& q, const std::string& where = "");

// Every row as JSON, for the Python report (python/granbox_report/quantities.json).
nlohmann::json quantities_json();
// One Markdown table of the groups named (docs/measurements.md blocks `<!-- quantities: G -->`).
std::string quantities_markdown(const std::vector<std::string>& groups);

}  // namespace granbox
