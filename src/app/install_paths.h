#pragma once
// Where granbox finds what it ships beside the binary: the Python report package
// (python/granbox_report) and the comparison plot script (scripts/plot_compare.py).
//
// Installed (`cmake --install`, the Debian package): <prefix>/bin/granbox finds them in
// <prefix>/share/granbox/ (python/, scripts/, scenes/), relative to the executable, so any
// prefix works and no source tree is needed. In the build tree (an executable under the build
// directory: granbox itself, the tests) they are the source tree's. GRANBOX_DATA_DIR names
// another directory laid out like share/granbox.
#include <string>

namespace granbox {

// The directory holding python/ and scripts/; throws std::runtime_error saying where it
// looked when there is none.
std::string granbox_data_dir();

}  // namespace granbox
