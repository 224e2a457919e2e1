#pragma once
// Bad input: one message naming the file, the line and the key. The CLI prints what() and
// exits with code 2, before any work starts.
#include <stdexcept>
#include <string>

namespace granbox {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(format(file, line, key, message)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)),
        message_(visible(message)) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }               // 0 when no line applies
  const std::string& key() const { return key_; }  // dotted key, e.g. "grains.packing_fraction"
  const std::string& message() const { return message_; }  // what() without file, line, key

 private:
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
    // Built with append(): GCC 12 warns falsely (-Wrestrict) on chained operator+.
    std::string s = file.empty() ? std::string("<scene>") : file;
    if (line > 0) s.append(":").append(std::to_string(line));
    s.append(": ");
    if (!key.empty()) s.append("key '").append(key).append("': ");
    s.append(message);
    return visible(s);
  }
  // Control characters written as \u00XX: a NUL in a value the message quotes must not cut
  // the message (what() is a C string) before its reason, nor another one break its line.
  static std::string visible(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
      const auto u = static_cast<unsigned char>(c);
      if (u >= 0x20 && u != 0x7f) {
        out.push_back(c);
        continue;
      }
      static const char kHex[] = "0123456789abcdef";
      out.append("\\u00").push_back(kHex[u >> 4]);
      out.push_back(kHex[u & 15]);
    }
    return out;
  }
  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

}  // namespace granbox
