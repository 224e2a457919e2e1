#include "run/resumable_csv.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "core/bounded_read.h"
#include "core/byte_codec.h"

namespace granbox {
namespace {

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
  std::uint64_t got = 0;
  out.value<std::uint64_t>(InputFile(path_, "an output of this run")
                               .checksum_prefix(static_cast<std::uint64_t>(valid), got));
  return out.take();
}

std::string ResumableCsv::check_saved(const std::string& path, const std::string& bytes) {
  try {
    ByteReader r(bytes, "the " + file_name(path) + " state is truncated");
    const auto valid = r.value<std::int64_t>();
    const auto sum = r.value<std::uint64_t>();
    // The one reader rule (core/bounded_read.h): a FIFO or a device is refused, and the
    // valid length is checked piece by piece, never held whole.
    if (valid < 0) return "the " + file_name(path) + " state is corrupt (a negative length)";
    std::uint64_t got = 0;
    const std::uint64_t prefix_sum = InputFile(path, "an output the checkpoint continues")
                                         .checksum_prefix(static_cast<std::uint64_t>(valid), got);
    if (got < static_cast<std::uint64_t>(valid))
      return path + " is shorter (" + std::to_string(got) + " bytes) than the " +
             std::to_string(valid) + " bytes the checkpoint continues";
    if (prefix_sum != sum)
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
