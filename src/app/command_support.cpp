#include "app/command_support.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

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

std::string self_executable() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "granbox";
  std::string path = self.string();
  const std::string deleted = " (deleted)";
  if (path.size() > deleted.size() &&
      path.compare(path.size() - deleted.size(), deleted.size(), deleted) == 0)
    path.resize(path.size() - deleted.size());
  return path;
}

const char* self_exec_file() {
  static const std::string file =
      access("/proc/self/exe", X_OK) == 0 ? std::string("/proc/self/exe") : self_executable();
  return file.c_str();
}

std::string run_end_reason(const std::string& run_dir) {
  try {
    std::ifstream in(std::filesystem::path(run_dir) / "summary.json");
    return nlohmann::json::parse(in).value("end_reason", std::string());
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace granbox
