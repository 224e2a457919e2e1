#pragma once
// The one atomic write of granbox (run outputs, packing files, snapshots, fields, frames):
// files that are either complete or absent. Write to a temporary file beside the target,
// fsync, rename over the target. A full disk or an unwritable directory throws
// std::runtime_error naming the path and the system error; the old file (if any) stays and
// no temporary file is left behind.
#include <string>
#include <string_view>

namespace granbox {

void write_file_atomic(const std::string& path, std::string_view contents);

}  // namespace granbox
