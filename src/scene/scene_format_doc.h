#pragma once
// The key tables of docs/scene-format.md, made from the rows of scene_tables.cpp. The file keeps
// its prose; each table sits between `<!-- keys: PATH [PATH...] -->` and `<!-- /keys -->` and is
// regenerated from the rows (`granbox keys --update docs/scene-format.md`; a test keeps the
// committed file current).
#include <string>
#include <vector>

namespace granbox {

// One Markdown table (key | unit | default | allowed) of the tables at `paths` (dotted, e.g.
// "run.box2d"; with more than one path each key is written with its table's path).
std::string scene_keys_markdown(const std::vector<std::string>& paths);

// Every table of the format, each under a heading: the whole key reference.
std::string scene_keys_reference();

// `text` with every key block regenerated. Throws std::invalid_argument naming the line of a
// block that names an unknown table or is not closed.
std::string regenerate_key_blocks(const std::string& text);

// The tables with keys that no block of `text` lists.
std::vector<std::string> tables_without_block(const std::string& text);

}  // namespace granbox
