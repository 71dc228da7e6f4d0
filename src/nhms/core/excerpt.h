#pragma once
// A file's line as a one-line message quotes it: a 2 MB line with terminal escapes in a CSV
// must not reach stderr as it is.

#include <cstddef>
#include <string>

namespace nhms {

// At most max_chars of `text`, its control characters escaped (Printable), then how many bytes
// it has in all when it was cut ("... (2097152 bytes in all)").
std::string Excerpt(const std::string& text, std::size_t max_chars = 80);

}  // namespace nhms
