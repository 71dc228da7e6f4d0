#pragma once
// Text for the one-line messages of docs/interfaces.md: numbers as people read them, and file
// content quoted without breaking the line.

#include <string>

namespace nhms {

// x with `significant_digits` digits ("%.*g"): 9 reads back any period or duration a user
// types, 17 any double.
std::string FormatNumber(double x, int significant_digits = 9);

// `text` with its control characters (a quoted newline, a tab) written as \xNN, so that a
// message quoting a file's own characters stays one line.
std::string Printable(const std::string& text);

}  // namespace nhms
