// results.json writer and reader (schema_version 1; docs/results.md, docs/results-schema.json).
//
// Writer: keys in a fixed, documented order (nlohmann::ordered_json) so identical results give identical bytes;
// doubles in the shortest form that reads back to the same double (nlohmann's to_chars: exact round trip, at most
// max_digits10 = 17 significant digits); every non-finite or missing number is null — never a bare NaN, which strict
// JSON parsers reject — and a missing episode metric gets its reason in "metric_status".
// Reader: ignores unknown fields, tolerates absent optional ones; errors name the field path
// ("results.json: episodes[3].status: must be one of completed, fell, diverged, error").
#pragma once

#include <string>

#include "reports/results_model.h"

namespace locobench::reports {

std::string ResultsToJsonString(const Results& results);
// Atomic (common/output_file.h).
void WriteResultsJson(const Results& results, const std::string& path);

// `source` names the input in error messages (a file path).
Results ResultsFromJsonString(const std::string& text, const std::string& source);
Results ReadResultsJson(const std::string& path);

// One episode row as a single line of JSON (the run journal, journal.jsonl) and back; the same form as an element of
// results.json's "episodes".
std::string EpisodeToJsonLine(const EpisodeRow& episode);
EpisodeRow EpisodeFromJsonLine(const std::string& line, const std::string& source);

}  // namespace locobench::reports
