#include "app/command_support.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/bounded_read.h"
#include "core/error.h"

namespace granbox {

int check_input(const std::function<void()>& checks) {
  try {
    checks();
    return 0;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

std::filesystem::path resolved_path(const std::filesystem::path& p) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  if (ec) r = fs::absolute(p);
  r = r.lexically_normal();
  while (!r.has_filename() && r != r.root_path()) r = r.parent_path();
  return r;
}

std::string run_end_reason(const std::string& run_dir) {
  try {
    const std::string text =
        read_bounded((std::filesystem::path(run_dir) / "summary.json").string(), "a run summary",
                     kJsonFileLimit, "a summary.json");
    return nlohmann::json::parse(text).value("end_reason", std::string());
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace granbox
