#include "core/doc_blocks.h"

#include <sstream>
#include <stdexcept>

namespace granbox {
namespace {

std::string opening(std::string_view name) { return "<!-- " + std::string(name) + ":"; }
std::string closing(std::string_view name) { return "<!-- /" + std::string(name) + " -->"; }

std::vector<std::string> args_of(const std::string& line, std::string_view name) {
  const std::size_t start = opening(name).size();
  const std::size_t end = line.rfind("-->");
  std::istringstream in(line.substr(
      start, end == std::string::npos || end < start ? std::string::npos : end - start));
  std::vector<std::string> args;
  for (std::string w; in >> w;) args.push_back(w);
  return args;
}

}  // namespace

std::string regenerate_doc_blocks(const std::string& text, std::string_view name,
                                  const DocGenerator& generate) {
  const std::string open = opening(name), close = closing(name);
  std::istringstream in(text);
  std::string out, line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    out += line + "\n";
    if (line.rfind(open, 0) != 0) continue;
    const int opened = number;
    const std::string where = "line " + std::to_string(opened) + ": ";
    const std::vector<std::string> args = args_of(line, name);
    if (args.empty()) throw std::invalid_argument(where + "the block names nothing");
    try {
      out += generate(args);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + e.what());
    }
    bool closed = false;
    while (!closed && std::getline(in, line)) {
      ++number;
      closed = line == close;
    }
    if (!closed) throw std::invalid_argument(where + "the block is not closed (" + close + ")");
    out += close + "\n";
  }
  return out;
}

std::vector<std::vector<std::string>> doc_block_args(const std::string& text,
                                                     std::string_view name) {
  const std::string open = opening(name);
  std::istringstream in(text);
  std::vector<std::vector<std::string>> blocks;
  for (std::string line; std::getline(in, line);)
    if (line.rfind(open, 0) == 0) blocks.push_back(args_of(line, name));
  return blocks;
}

}  // namespace granbox
