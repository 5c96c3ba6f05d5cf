#include "common/error.h"

namespace locobench {
namespace {

std::string JoinMessage(const std::string& file, const std::string& field, const std::string& message) {
  std::string out;
  if (!file.empty()) out += file + ": ";
  if (!field.empty()) out += field + ": ";
  return out + message;
}

}  // namespace

InputError::InputError(const std::string& file, const std::string& field, const std::string& message)
    : std::runtime_error(JoinMessage(file, field, message)), file_(file), field_(field), message_(message) {}

void ThrowInternalError(const char* condition, const char* file, int line, const std::string& message) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) + ": internal invariant failed: " + condition +
                      (message.empty() ? "" : " (" + message + ")"));
}

}  // namespace locobench
