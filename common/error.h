// Error tiers shared by every room (design.md "Conventions"):
//  - InputError: bad user input (a file, a field, a flag). The command line prints what() and exits 2.
//  - LOCO_DEMAND: an internal invariant. Always checked, also in Release builds; throws InternalError.
// A diverging simulation is neither: it becomes an episode status (see episodes/episode.h).
#pragma once

#include <stdexcept>
#include <string>

namespace locobench {

// "file: field: what is wrong". Either part may be empty when it does not apply.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& message);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  // The message without the file and field (what() is "file: field: message"), to re-issue it with more context.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::string field_;
  std::string message_;
};

class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void ThrowInternalError(const char* condition, const char* file, int line, const std::string& message);

}  // namespace locobench

#define LOCO_DEMAND(condition, message)                                                           \
  do {                                                                                            \
    if (!(condition)) ::locobench::ThrowInternalError(#condition, __FILE__, __LINE__, (message)); \
  } while (false)
