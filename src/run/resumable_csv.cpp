#include "run/resumable_csv.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "core/byte_codec.h"

namespace granbox {
namespace {

std::string read_prefix(const std::string& path, std::int64_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(std::max<std::int64_t>(bytes, 0)), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

std::string file_name(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

ResumableCsv::ResumableCsv(std::string path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {}

void ResumableCsv::row(const std::vector<double>& values) {
  if (!csv_) csv_ = std::make_unique<CsvWriter>(path_, columns_);
  csv_->row(values);
}

void ResumableCsv::flush() {
  if (csv_) csv_->flush();
}

std::string ResumableCsv::save_state() {
  ByteWriter out;
  flush();
  const std::int64_t valid = csv_ ? csv_->bytes_written() : 0;
  out.value<std::int64_t>(valid);
  out.value<std::uint64_t>(fnv1a64(read_prefix(path_, valid)));
  return out.take();
}

std::string ResumableCsv::check_saved(const std::string& path, const std::string& bytes) {
  try {
    ByteReader r(bytes, "the " + file_name(path) + " state is truncated");
    const auto valid = r.value<std::int64_t>();
    const auto sum = r.value<std::uint64_t>();
    const std::string prefix = read_prefix(path, valid);
    if (static_cast<std::int64_t>(prefix.size()) < valid)
      return path + " is shorter (" + std::to_string(prefix.size()) + " bytes) than the " +
             std::to_string(valid) + " bytes the checkpoint continues";
    if (fnv1a64(prefix) != sum)
      return path + " was changed after the checkpoint was written (its first " +
             std::to_string(valid) + " bytes differ)";
    return "";
  } catch (const std::runtime_error& e) {
    return e.what();
  }
}

void ResumableCsv::restore_state(const std::string& bytes) {
  if (const std::string why = check_saved(path_, bytes); !why.empty())
    throw std::runtime_error("cannot resume: " + why);
  ByteReader r(bytes, "checkpoint: the " + file_name(path_) + " state is truncated");
  const auto valid = r.value<std::int64_t>();
  csv_ = std::make_unique<CsvWriter>(path_, columns_.size(), valid);
}

}  // namespace granbox
