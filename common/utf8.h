// Names that reach JSON output from file and folder names or XML (a robot named after its URDF, a link name): JSON
// holds only UTF-8 and nlohmann's writer throws on anything else, which ended commands with `--json` as exit 3. They
// are refused when read instead.
#pragma once

#include <string>

namespace locobench {

bool IsUtf8(const std::string& text);

// InputError(file, field, "is not valid UTF-8 ...") unless `text` is valid UTF-8.
void CheckUtf8(const std::string& text, const std::string& file, const std::string& field);

}  // namespace locobench
