cmake_minimum_required(VERSION 3.25)
project(granbox VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRANBOX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRANBOX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRANBOX_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(GRANBOX_BUILD_RENDER "Build the OSMesa renderer" ON)
option(GRANBOX_FUZZ "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)

# Warnings on; no fused multiply-add contraction so that builds agree bit for bit.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(GRANBOX_FUZZ)
  # Coverage instrumentation for every library the fuzz targets reach (clang only).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GRANBOX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d 2.4 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

include(GNUInstallDirs)
add_subdirectory(src)
if(GRANBOX_BUILD_RENDER)
  add_subdirectory(render)
endif()

# `cmake --install BUILD --prefix P`: P/bin/granbox and, in P/share/granbox, what it runs
# beside itself (src/app/install_paths.h) and the shipped scenes; the docs in P/share/doc.
install(DIRECTORY python/granbox_report DESTINATION ${CMAKE_INSTALL_DATADIR}/granbox/python
  PATTERN "__pycache__" EXCLUDE)
install(PROGRAMS scripts/plot_compare.py DESTINATION ${CMAKE_INSTALL_DATADIR}/granbox/scripts)
install(DIRECTORY scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/granbox)
install(FILES README.md ARCHITECTURE.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs PATTERN "results" EXCLUDE)

# A Debian package of the same: cpack -G DEB in the build directory (scripts/build-deb.sh).
set(CPACK_PACKAGE_NAME granbox)
set(CPACK_PACKAGE_VENDOR "granbox developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "dense 2D granular media with driven intruders (box2d and soft-disk DEM engines)")
set(CPACK_PACKAGE_CONTACT "granbox developers <granbox@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the shared libraries, from dpkg-shlibdeps
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib, ffmpeg")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "parallel, slurm-wlm")
include(CPack)

if(GRANBOX_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(GRANBOX_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(GRANBOX_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
