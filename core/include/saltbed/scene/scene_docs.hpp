#pragma once
// docs/scenes.md's key tables, generated from the scene schema
// (scene_schema.hpp). The document marks each table with
//
//   <!-- keys: flow -->            (or "top" for name and seed; several
//   ...generated table...           tables: "run run.start")
//   <!-- /keys -->
//
// and update_scene_docs replaces what lies between the marks; the prose
// around them is kept. `saltbed scene-docs` runs it, and a test fails when
// the committed document differs from its update.

#include <string>
#include <string_view>

namespace saltbed {

// The Markdown table of the keys of the named tables ("top" is the top
// level), separated by spaces, in schema order.
std::string scene_key_table(std::string_view tables);

// `text` with every marked table regenerated. Throws InputError for a mark
// without its end or naming a table the schema does not have, and when a
// table of the schema has no mark (a document without the marks included).
std::string update_scene_docs(std::string_view text);

}  // namespace saltbed
