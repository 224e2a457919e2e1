#pragma once
// Scene files (TOML) -> Scene, and Scene -> resolved TOML. Keys: docs/scene-format.md.
#include <string>
#include <vector>

#include "core/error.h"
#include "core/scene.h"

namespace granbox {

// Reads and validates a scene file. overrides are "dotted.key=value" strings (TOML values)
// applied before validation, as if written in the file. Throws InputError on bad input.
Scene read_scene_file(const std::string& path, const std::vector<std::string>& overrides = {});

// The text of a scene or series file; throws InputError for a path that is not a readable
// regular file, or a file with no key at all (empty, or comments only: granbox does not run
// its built-in defaults from a file that says nothing). `what`: "scene" or "series".
std::string read_scene_text(const std::string& path, const std::string& what);

// A refusal found after reading (line 0, a scene key) placed where the key comes from: its
// line in the file, "(given by --set)" for an override, or a note that the file does not give
// it (its default applies). Other errors are returned unchanged.
InputError locate_refusal(const InputError& e, const std::string& path,
                          const std::vector<std::string>& overrides);

// Same, from a string (tests, fuzzing). source_name is used in messages.
Scene read_scene_string(const std::string& text, const std::string& source_name,
                        const std::vector<std::string>& overrides = {});

// The fully resolved scene as a TOML document that read_scene_string reads back unchanged
// (every key, the materials used included). Throws std::invalid_argument when two
// different materials share a name (a file cannot express that).
std::string write_scene_toml(const Scene& scene);

// A resolved scene's text without its comments, whole lines (they name the file it was read
// from) and the explanations after the values: two scenes are the same run when these agree,
// whatever a later version's comments say.
std::string without_comments(const std::string& scene_text);

// One line of TOML without its trailing comment (a '#' outside a "..." string) and the blanks
// before it.
std::string without_trailing_comment(const std::string& line);

// Conditions that are allowed but suspicious (e.g. run.dem.dt above 10% of the Rayleigh
// time), one sentence each, for the CLI to print; empty when there are none.
std::vector<std::string> scene_warnings(const Scene& scene);

}  // namespace granbox
