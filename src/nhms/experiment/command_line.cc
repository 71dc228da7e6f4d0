#include "nhms/experiment/command_line.h"

#include <cstring>

#include "nhms/core/errors.h"

namespace nhms {

std::vector<std::string> SplitCommandLine(const std::string& line, const std::string& flag) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;  // ' or " while inside quotes
  const auto refuse = [&](const std::string& why) {
    return InputError(flag + " '" + line + "': " + why);
  };
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote == '\'') {
      if (c == '\'')
        quote = 0;
      else
        word += c;
    } else if (quote == '"') {
      if (c == '"') {
        quote = 0;
      } else if (c == '\\' && i + 1 < line.size() && std::strchr("\"\\$`", line[i + 1])) {
        word += line[++i];
      } else {
        word += c;
      }
    } else if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      in_word = true;
      if (c == '\'' || c == '"') {
        quote = c;
      } else if (c == '\\') {
        if (i + 1 == line.size()) throw refuse("ends with a lone \\");
        word += line[++i];
      } else {
        word += c;
      }
    }
  }
  if (quote != 0) throw refuse(std::string("a ") + quote + " is not closed");
  if (in_word) words.push_back(word);
  if (words.empty()) throw refuse("no program to run");
  return words;
}

}  // namespace nhms
