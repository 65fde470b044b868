#pragma once
// results.json pieces shared by the writer and the merge of shards (internal to the library).
#include <nlohmann/json.hpp>
#include <string>

namespace walkmate::bench {

/// The "summary" object over the rows of results.json (one place for how it is counted).
nlohmann::json results_summary(const nlohmann::json& rows);
/// The document as written: every string made valid UTF-8, indented, newline-terminated.
std::string results_document_text(nlohmann::json doc);

}  // namespace walkmate::bench
