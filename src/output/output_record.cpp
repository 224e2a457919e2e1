#include "output/output_record.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/atomic_file.h"
#include "core/bounded_read.h"

namespace granbox {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHeader = "granbox outputs 1";

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

bool parse_hex(const std::string& text, std::uint64_t& v) {
  if (text.size() != 16) return false;
  v = 0;
  for (const char c : text) {
    const int d = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
    if (d < 0) return false;
    v = v * 16 + static_cast<std::uint64_t>(d);
  }
  return true;
}

// Every regular file under dir (relative paths), not descending into links or into folders
// that hold a record of their own; `folders` gets every folder descended.
void collect_files(const fs::path& dir, const std::string& prefix, std::vector<std::string>& out,
                   std::vector<std::string>& folders) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code st_ec;
    const fs::file_status st = it->symlink_status(st_ec);
    if (st_ec) continue;
    if (fs::is_regular_file(st)) {
      if (prefix.empty() && name == kOutputRecordName) continue;
      out.push_back(prefix + name);
    } else if (fs::is_directory(st)) {
      if (fs::exists(it->path() / kOutputRecordName, st_ec)) continue;  // another command's
      folders.push_back(prefix + name);
      collect_files(it->path(), prefix + name + "/", out, folders);
    }
  }
}

}  // namespace

bool file_checksum(const std::string& path, std::uint64_t& size, std::uint64_t& checksum) {
  try {
    const InputFile in(path, "an output");
    std::uint64_t got = 0;
    checksum = in.checksum_prefix(in.size(), got);
    size = got;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

std::optional<OutputRecord> read_output_record(const std::string& dir) {
  const std::string path = (fs::path(dir) / kOutputRecordName).string();
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(path, ec))) return std::nullopt;
  std::string text;
  try {
    text = read_bounded(path, "an output record", kJsonFileLimit, "an output record");
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) return std::nullopt;
  OutputRecord r;
  bool command = false, state = false;
  while (std::getline(in, line)) {
    const std::size_t sp = line.find(' ');
    const std::string word = line.substr(0, sp);
    const std::string rest = sp == std::string::npos ? "" : line.substr(sp + 1);
    if (word == "command") {
      r.command = rest;
      command = !rest.empty();
    } else if (word == "state") {
      if (rest != "open" && rest != "closed") return std::nullopt;
      r.open = rest == "open";
      state = true;
    } else if (word == "source") {
      r.source = rest;
    } else if (word == "dir") {
      RecordedFile f;
      f.path = rest;
      f.folder = true;
      if (f.path.empty() || f.path[0] == '/') return std::nullopt;
      r.files.push_back(std::move(f));
    } else if (word == "file" || word == "external") {
      std::istringstream words(rest);
      RecordedFile f;
      std::string size, sum;
      if (!(words >> size >> sum)) return std::nullopt;
      std::getline(words, f.path);
      if (f.path.empty() || f.path[0] != ' ') return std::nullopt;
      f.path.erase(0, 1);
      try {
        f.size = std::stoull(size);
      } catch (const std::exception&) {
        return std::nullopt;
      }
      if (!parse_hex(sum, f.checksum) || f.path.empty()) return std::nullopt;
      f.external = word == "external";
      if (f.external != (f.path[0] == '/')) return std::nullopt;
      r.files.push_back(std::move(f));
    } else if (!line.empty()) {
      return std::nullopt;
    }
  }
  if (!command || !state) return std::nullopt;
  return r;
}

void write_output_record(const std::string& dir, const OutputRecord& r) {
  std::string text = std::string(kHeader) + "\n";
  text += "command " + r.command + "\n";
  text += std::string("state ") + (r.open ? "open" : "closed") + "\n";
  text += "source " + r.source + "\n";
  for (const RecordedFile& f : r.files)
    text += f.folder ? "dir " + f.path + "\n"
                     : std::string(f.external ? "external " : "file ") + std::to_string(f.size) +
                           " " + hex(f.checksum) + " " + f.path + "\n";
  write_file_atomic((fs::path(dir) / kOutputRecordName).string(), text);
}

void open_output_record(const std::string& dir, const std::string& command,
                        const std::string& source) {
  OutputRecord r;
  if (auto before = read_output_record(dir); before && before->command == command)
    r = std::move(*before);
  r.command = command;
  r.open = true;
  if (!source.empty()) r.source = source;
  write_output_record(dir, r);
}

void close_output_record(const std::string& dir, const std::string& command,
                         const std::string& source, const std::vector<std::string>& external,
                         const std::function<bool(const std::string&)>& keep) {
  OutputRecord r;
  r.command = command;
  r.open = false;
  r.source = source;
  if (source.empty())
    if (auto before = read_output_record(dir)) r.source = before->source;
  std::vector<std::string> files, folders;
  collect_files(dir, "", files, folders);
  std::sort(files.begin(), files.end());
  std::sort(folders.begin(), folders.end());
  for (const std::string& rel : folders) {
    RecordedFile f;
    f.path = rel;
    f.folder = true;
    r.files.push_back(std::move(f));
  }
  for (const std::string& rel : files) {
    if (keep && !keep(rel)) continue;
    RecordedFile f;
    f.path = rel;
    if (file_checksum((fs::path(dir) / rel).string(), f.size, f.checksum))
      r.files.push_back(std::move(f));
  }
  for (const std::string& path : external) {
    RecordedFile f;
    f.path = fs::absolute(path).lexically_normal().string();
    f.external = true;
    if (file_checksum(f.path, f.size, f.checksum)) r.files.push_back(std::move(f));
  }
  write_output_record(dir, r);
}

void update_output_record(const std::string& dir, const std::vector<std::string>& paths) {
  std::optional<OutputRecord> r = read_output_record(dir);
  if (!r) return;
  for (const std::string& rel : paths) {
    r->files.erase(std::remove_if(r->files.begin(), r->files.end(),
                                  [&](const RecordedFile& f) { return f.path == rel; }),
                   r->files.end());
    RecordedFile f;
    f.path = rel;
    std::error_code ec;
    if (fs::is_regular_file(fs::symlink_status(fs::path(dir) / rel, ec)) &&
        file_checksum((fs::path(dir) / rel).string(), f.size, f.checksum))
      r->files.push_back(std::move(f));
  }
  std::sort(r->files.begin(), r->files.end(),
            [](const RecordedFile& a, const RecordedFile& b) { return a.path < b.path; });
  write_output_record(dir, *r);
}

}  // namespace granbox
