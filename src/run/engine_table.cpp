#include "run/engine_table.h"

#include <filesystem>

#include "core/number_text.h"

namespace granbox {
namespace {

std::vector<std::string> census_columns(const Engine& engine) {
  std::vector<std::string> columns = {"t_s", "step"};
  for (const auto& [name, value] : engine.census()) columns.push_back(name);
  return columns;
}

}  // namespace

EngineTable::EngineTable(std::string path, const Engine& engine)
    : engine_(engine), columns_(census_columns(engine)), csv_(std::move(path), columns_) {}

void EngineTable::on_sample(const SampleView& sample) {
  if (empty()) return;
  std::vector<double> row = {sample.time, static_cast<double>(sample.step)};
  for (const auto& [name, value] : engine_.census()) row.push_back(value);
  csv_.row(row);
  csv_.flush();
}

void EngineTable::on_end(nlohmann::json& summary) {
  csv_.flush();
  add_summary_note(summary, "engine_csv_note", note_);
}

void EngineTable::restore_missing(double time) {
  std::filesystem::remove(csv_.path());
  note_ =
      "the checkpoint this run resumed from was written without engine.csv: its rows start "
      "at the resume, t = " +
      format_plain(time) + " s";
}

}  // namespace granbox
