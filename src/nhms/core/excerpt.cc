#include "nhms/core/excerpt.h"

#include "nhms/core/message_text.h"

namespace nhms {

std::string Excerpt(const std::string& text, std::size_t max_chars) {
  if (text.size() <= max_chars) return Printable(text);
  return Printable(text.substr(0, max_chars)) + "... (" + std::to_string(text.size()) +
         " bytes in all)";
}

}  // namespace nhms
