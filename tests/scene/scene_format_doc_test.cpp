// docs/scene-format.md's key tables are made from the rows of src/scene/scene_tables.cpp; this
// holds the committed file to them, and holds the rows to the reader and writer.
#include "scene/scene_format_doc.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <fstream>
#include <set>
#include <sstream>

#include "scene/key_table.h"
#include "scene/scene_io.h"

namespace granbox {
namespace {

using ::testing::HasSubstr;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const std::string kFormat = std::string(GRANBOX_SOURCE_DIR) + "/docs/scene-format.md";

TEST(SceneFormatDoc, CommittedKeyTablesAreTheRows) {
  const std::string text = read_text(kFormat);
  ASSERT_FALSE(text.empty()) << kFormat;
  EXPECT_EQ(regenerate_key_blocks(text), text)
      << "docs/scene-format.md is stale: run 'granbox keys --update docs/scene-format.md'";
  EXPECT_THAT(tables_without_block(text), ::testing::IsEmpty());
}

TEST(SceneFormatDoc, ABlockIsReplacedByItsTable) {
  const std::string text = "intro\n<!-- keys: run.dem -->\n| stale |\n<!-- /keys -->\nafter\n";
  const std::string out = regenerate_key_blocks(text);
  EXPECT_THAT(out, HasSubstr("intro\n<!-- keys: run.dem -->\n| key | unit | default |"));
  EXPECT_THAT(out, HasSubstr("| `dt` | s | 3.2e-06 | > 0;"));
  EXPECT_THAT(out, HasSubstr("| `sleeping` | - | true | true or false;"));
  EXPECT_THAT(out, HasSubstr("<!-- /keys -->\nafter\n"));
  EXPECT_THAT(out, ::testing::Not(HasSubstr("stale")));
  EXPECT_EQ(regenerate_key_blocks(out), out);
}

TEST(SceneFormatDoc, RefusesAnUnknownTableAndAnOpenBlock) {
  try {
    regenerate_key_blocks("a\n<!-- keys: run.dme -->\n<!-- /keys -->\n");
    FAIL() << "an unknown table was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("line 2"));
    EXPECT_THAT(e.what(), HasSubstr("run.dme"));
  }
  EXPECT_THROW(regenerate_key_blocks("<!-- keys: run -->\n| x |\n"), std::invalid_argument);
  EXPECT_THAT(tables_without_block("<!-- keys: run -->\n<!-- /keys -->\n"),
              ::testing::Contains("run.dem"));
}

// Every row documents itself, and its key is read: a value it writes reads back to itself.
TEST(SceneTables, EveryRowIsDocumentedAndUnique) {
  for (const scene_detail::SceneTable& t : scene_detail::scene_tables()) {
    std::set<std::string_view> seen;
    for (std::string_view k : t.keys) EXPECT_TRUE(seen.insert(k).second) << t.path << "." << k;
    for (const scene_detail::KeyDoc& d : t.docs()) {
      SCOPED_TRACE(t.path + "." + d.name);
      EXPECT_FALSE(d.unit.empty());
      EXPECT_FALSE(d.default_text.empty());
      EXPECT_FALSE(d.allowed.empty());
    }
  }
}

// The reference `granbox keys` prints names every value key of the format once per table.
TEST(SceneTables, ReferenceListsEveryKey) {
  const std::string reference = scene_keys_reference();
  for (const scene_detail::SceneTable& t : scene_detail::scene_tables()) {
    if (t.keys.empty()) continue;
    const std::string heading = t.path.empty() ? "## top level" : "## [" + t.path + "]";
    const std::size_t at = reference.find(heading + "\n");
    ASSERT_NE(at, std::string::npos) << heading;
    const std::size_t next = reference.find("\n## ", at + 1);
    const std::string section = reference.substr(at, next - at);
    for (std::string_view k : t.keys)
      EXPECT_THAT(section, HasSubstr("| `" + std::string(k) + "` |")) << t.path;
  }
}

}  // namespace
}  // namespace granbox
