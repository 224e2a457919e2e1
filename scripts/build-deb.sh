#!/usr/bin/env bash
# A Debian package of granbox from this tree: build/deb/granbox_<version>_<arch>.deb, which
# installs /usr/bin/granbox, /usr/share/granbox (the report's Python package, the comparison
# plot script, the scenes) and /usr/share/doc/granbox. Its Depends come from dpkg-shlibdeps
# (the shared libraries the binary links: Box2D, OSMesa, ...) plus python3.
# Usage: bash scripts/build-deb.sh      then, as root: apt-get install ./build/deb/granbox_*.deb
set -euo pipefail
cd "$(dirname "$0")/.."
command -v dpkg-shlibdeps > /dev/null || { echo "error: needs dpkg-dev (apt-get install dpkg-dev)" >&2; exit 1; }
cmake -S . -B build/deb -G Ninja -DCMAKE_BUILD_TYPE=Release -DGRANBOX_BUILD_TESTS=OFF \
  -DGRANBOX_BUILD_BENCH=OFF > /dev/null
cmake --build build/deb
(cd build/deb && cpack -G DEB > cpack.log) || { tail -20 build/deb/cpack.log >&2; exit 1; }
ls build/deb/granbox_*.deb
