#!/usr/bin/env bash
# granbox installed: `cmake --install` into a temporary prefix, then, from a directory outside
# both the source and the build tree, with no hint of where either is: --version, `check` of an
# installed scene and series, a short `run`, `report` (tables and plots, the Python package
# found beside the installed binary), and a clear error for a binary copied away from its data.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=${1:?usage: install_test.sh BUILD_DIR SOURCE_DIR}
source_dir=${2:?}
tmp=$(mktemp -d /tmp/granbox_install_test_XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log" || fail "cmake --install: $(tail -3 "$tmp/install.log")"
gb="$tmp/prefix/bin/granbox"
share="$tmp/prefix/share/granbox"
[ -x "$gb" ] || fail "no $gb"
[ -f "$share/python/granbox_report/__init__.py" ] || fail "no Python package in $share"
[ -f "$share/scripts/plot_compare.py" ] || fail "no plot_compare.py in $share"
[ -f "$share/scenes/small.toml" ] || fail "no scenes in $share"

mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
# Nothing that points back to the trees: no PYTHONPATH, no granbox variables.
unset PYTHONPATH GRANBOX_DATA_DIR GRANBOX_PYTHON_DIR GRANBOX_PYTHON || true

version=$("$gb" --version)
want=$(sed -n 's/^project(granbox VERSION \([0-9.]*\).*/\1/p' "$source_dir/CMakeLists.txt")
[ "$version" = "granbox $want" ] || fail "--version says '$version', CMakeLists.txt '$want'"

"$gb" check "$share/scenes/small.toml" > check.txt || fail "check small.toml"
"$gb" check "$share/scenes/paper/thrust_map.toml" > series.txt || fail "check thrust_map.toml"
grep -q "48 cases" series.txt || fail "thrust_map.toml: $(head -1 series.txt)"

"$gb" run "$share/scenes/small.toml" --set run.duration=0.1 --set run.drag_skip=0 \
  -o run --force -q || fail "run"
[ -f run/DONE ] || fail "run: no DONE"
grep -q "\"granbox_version\": \"$want\"" run/summary.json || fail "summary.json's granbox_version"

"$gb" report run -o rep 2> report.log || fail "report: $(cat report.log)"
[ -s rep/cases.csv ] && [ -s rep/report.md ] || fail "report: no tables"
if /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
  [ -s rep/drag_time_series.png ] || fail "report: no plot ($(cat report.log))"
fi

# The binary alone, away from its share/: one clear error, exit 1, nothing run.
cp "$gb" "$tmp/lone-granbox"
if "$tmp/lone-granbox" report run -o rep2 2> lone.log; then fail "a lone binary ran report"; fi
grep -q "is not where it is installed" lone.log || fail "lone binary: $(cat lone.log)"
[ ! -e rep2 ] || fail "a lone binary wrote rep2"
echo "install test: ok ($tmp/prefix)"
