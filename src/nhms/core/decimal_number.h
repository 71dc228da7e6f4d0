#pragma once
// A number in a file the user wrote (a CSV row): decimal, as people write it. strtod alone also
// takes "0x10" (16), "inf", "nan" and leading blanks; none of them is a time or a position.

#include <string>

namespace nhms {

// The whole of `text` as a finite decimal number ("-1.5", "2e-3", "+7."), or false: no
// hexadecimal, no inf or nan, no blanks, nothing after the number, no overflow.
bool ParseDecimalNumber(const std::string& text, double* value);

}  // namespace nhms
