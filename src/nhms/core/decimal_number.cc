#include "nhms/core/decimal_number.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace nhms {

bool ParseDecimalNumber(const std::string& text, double* value) {
  // Digits, one sign, a point and an exponent only: what strtod reads beyond them (0x, inf, nan)
  // is refused by the characters alone.
  if (text.empty() || text.find_first_not_of("0123456789+-.eE") != std::string::npos) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  return *end == '\0' && errno != ERANGE && std::isfinite(*value);
}

}  // namespace nhms
