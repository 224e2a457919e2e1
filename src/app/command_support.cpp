#include "app/command_support.h"

#include <filesystem>
#include <iostream>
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
  return ec ? std::string("granbox") : self.string();
}

}  // namespace granbox
