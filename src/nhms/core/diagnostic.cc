#include "nhms/core/diagnostic.h"

#include <cstdlib>
#include <cstring>
#include <utility>

namespace nhms {
namespace {

constexpr char kTag[] = "nhms-diagnostic ";

}  // namespace

std::string DiagnosticLine(const Diagnostic& d) {
  return kTag + std::to_string(d.code) + " " + d.program + "\t" + d.message + "\n";
}

std::optional<Diagnostic> ParseDiagnosticLine(const std::string& line) {
  if (line.rfind(kTag, 0) != 0) return std::nullopt;
  const std::size_t code_at = std::strlen(kTag);
  const std::size_t space = line.find(' ', code_at);
  const std::size_t tab = line.find('\t', code_at);
  if (space == std::string::npos || tab == std::string::npos || tab < space || space == code_at) {
    return std::nullopt;
  }
  Diagnostic d;
  for (std::size_t i = code_at; i < space; ++i) {
    if (line[i] < '0' || line[i] > '9' || i - code_at > 2) return std::nullopt;
    d.code = d.code * 10 + (line[i] - '0');
  }
  d.program = line.substr(space + 1, tab - space - 1);
  d.message = line.substr(tab + 1);
  return d;
}

bool StructuredDiagnosticsRequested() {
  const char* value = std::getenv(kDiagnosticsVariable);
  return value != nullptr && std::strcmp(value, "line") == 0;
}

void DiagnosticReader::Take(const std::string& chunk) {
  partial_ += chunk;
  std::size_t start = 0;
  for (std::size_t end; (end = partial_.find('\n', start)) != std::string::npos; start = end + 1) {
    const std::string line = partial_.substr(start, end - start);
    if (auto d = ParseDiagnosticLine(line)) {
      diagnostic_ = std::move(d);
    } else {
      std::fprintf(relay_, "%s\n", line.c_str());
    }
  }
  partial_.erase(0, start);
}

void DiagnosticReader::Finish() {
  if (partial_.empty()) return;
  Take("\n");
}

}  // namespace nhms
