#pragma once
// Generated tables inside hand-written Markdown: a block `<!-- NAME: ARG ARG... -->` ...
// `<!-- /NAME -->` holds what `generate(args)` makes, and is regenerated from it (the scene
// keys of docs/scene-format.md, the measured quantities of docs/measurements.md). A test per
// file holds the committed text to the code.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace granbox {

using DocGenerator = std::function<std::string(const std::vector<std::string>& args)>;

// `text` with every NAME block regenerated. Throws std::invalid_argument naming the line of a
// block that is not closed, names nothing, or whose generator throws std::invalid_argument.
std::string regenerate_doc_blocks(const std::string& text, std::string_view name,
                                  const DocGenerator& generate);

// The arguments of every NAME block of `text`, in order.
std::vector<std::vector<std::string>> doc_block_args(const std::string& text,
                                                     std::string_view name);

}  // namespace granbox
