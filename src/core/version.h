#pragma once
// The version of this build: CMakeLists.txt's project(granbox VERSION ...), the one place it
// is set (granbox --version, summary.json's granbox_version, the Debian package).
#ifndef GRANBOX_VERSION
#error "GRANBOX_VERSION comes from CMakeLists.txt (project VERSION), given to granbox_core"
#endif

namespace granbox {

inline const char* granbox_version() { return GRANBOX_VERSION; }

}  // namespace granbox
