#include "scene/key_table.h"

#include <cstdio>

namespace granbox::scene_detail {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04X", c);
      out += escaped;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string toml_key(const std::string& key) {
  const bool bare = !key.empty() && key.find_first_not_of(
                                        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                        "0123456789_-") == std::string::npos;
  return bare ? key : quoted(key);
}

std::string point_text(const Vec2& p) {
  // Built with append(): GCC 12 warns falsely (-Wrestrict) on "[" + std::string.
  std::string text = "[";
  text.append(format_number(p.x())).append(", ").append(format_number(p.y()));
  return text.append("]");
}

std::string names_text(const std::vector<std::string_view>& names) {
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k) text += k + 1 == names.size() ? " or " : ", ";
    text += "`\"" + std::string(names[k]) + "\"`";
  }
  return text;
}

void TomlWriter::table(const std::string& header) { out_ += "\n[" + header + "]\n"; }

void TomlWriter::line(const std::string& key, const std::string& value,
                      const std::string& comment) {
  std::string text = key + " = " + value;
  if (!comment.empty()) text.append(text.size() < 44 ? 44 - text.size() : 1, ' ');
  out_ += text + (comment.empty() ? "" : "# " + comment) + "\n";
}

}  // namespace granbox::scene_detail
