// The readers of a results directory (reports/results_json.h): a journal line and a whole results.json, on arbitrary
// bytes. Seeds: tests/reports/data and the journal and results.json of a smoke run.
#include "common/error.h"
#include "reports/results_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    locobench::reports::EpisodeFromJsonLine(text, "journal.jsonl:2");
  } catch (const locobench::InputError&) {
  }
  try {
    locobench::reports::ResultsFromJsonString(text, "results.json");
  } catch (const locobench::InputError&) {
  }
  return 0;
}
