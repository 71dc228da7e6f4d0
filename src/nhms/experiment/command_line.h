#pragma once
// nhms-run --controller-command 'CMD ARGS': the words of a command line as a POSIX shell splits
// them (blanks between words; '...' literal; "..." with \" \\ \$ \` escaped; \ outside quotes
// escapes the next character), with no expansion of variables, globs or tildes: the program is
// started directly, without a shell.

#include <string>
#include <vector>

namespace nhms {

// InputError naming `flag` when the line has no word or ends inside quotes or after a lone \.
std::vector<std::string> SplitCommandLine(const std::string& line, const std::string& flag);

}  // namespace nhms
