#pragma once
// The command line's numeric options, one row each (as the scene keys have one): its verb,
// name, type, range and help. main.cpp adds every such option through add_checked_option,
// so each is checked the same way on every verb (refused at exit 2 naming the option, before
// any work); docs/command-line.md's tables are made from the rows (`granbox options`).
#include <CLI/CLI.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace granbox {

struct OptionRow {
  std::string_view verb;  // run, compare, render, sweep, sweep-case
  std::string_view name;  // "--jobs" (the long name; a short one is added where it exists)
  std::string_view type;  // "integer" or "seconds"
  double min = 0;         // the smallest allowed value
  double max = 0;         // the largest
  bool min_open = false;  // min itself not allowed (a duration > 0)
  std::string_view help;
};

// Every row, in the order of `granbox --help`.
const std::vector<OptionRow>& option_rows();

// Adds verb's option `names` ("-j,--jobs") with the row's help and range check.
CLI::Option* add_checked_option(CLI::App* command, std::string_view verb, const std::string& names,
                                int& target);
CLI::Option* add_checked_option(CLI::App* command, std::string_view verb, const std::string& names,
                                double& target);

// The Markdown table of `verb`'s numeric options (docs/command-line.md, `granbox options`).
std::string options_markdown(const std::vector<std::string>& verbs);

}  // namespace granbox
