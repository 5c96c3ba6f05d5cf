#include "common/utf8.h"

#include <nlohmann/json.hpp>

#include "common/error.h"

namespace locobench {

bool IsUtf8(const std::string& text) {
  try {
    (void)nlohmann::json(text).dump();  // the writer's own test of the bytes
    return true;
  } catch (const nlohmann::json::type_error&) {
    return false;
  }
}

void CheckUtf8(const std::string& text, const std::string& file, const std::string& field) {
  if (!IsUtf8(text)) {
    throw InputError(file, field, "is not valid UTF-8 (results and --json output are JSON, which holds only UTF-8)");
  }
}

}  // namespace locobench
