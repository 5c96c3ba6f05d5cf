#include "bench/command.h"

#include <cstdlib>

#ifndef LOCOBENCH_SOURCE_DIR
#define LOCOBENCH_SOURCE_DIR "."
#endif

namespace locobench::bench {

std::string DataRoot() {
  if (const char* home = std::getenv("LOCOBENCH_HOME"); home != nullptr && *home != '\0') return home;
  return LOCOBENCH_SOURCE_DIR;
}

}  // namespace locobench::bench
