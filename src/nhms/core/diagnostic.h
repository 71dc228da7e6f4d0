#pragma once
// Why a program ended, as a value a parent can read (docs/interfaces.md, "Diagnostics"). A person
// reads "PROGRAM: message" on stderr; a program started with $NHMS_DIAGNOSTICS=line (nhms-run's
// nhms-sim) writes the same failure as one structured line instead, which its parent reads back
// (DiagnosticReader) as the exit code, program and message it was: no parent parses prose or
// knows how a child's lines begin.

#include <cstdio>
#include <optional>
#include <string>

namespace nhms {

inline constexpr char kDiagnosticsVariable[] = "NHMS_DIAGNOSTICS";  // "line": structured

struct Diagnostic {
  int code = 0;         // the exit code the program ends with (errors.h)
  std::string program;  // who says it, e.g. "nhms-sim"
  std::string message;  // one line, without the program's name
  // As a person reads it: "nhms-sim: message".
  std::string Text() const { return program + ": " + message; }
};

// The structured line, newline included: "nhms-diagnostic 2 nhms-sim\tmessage\n".
std::string DiagnosticLine(const Diagnostic& diagnostic);
// A line (without its newline) that DiagnosticLine wrote; nullopt for any other line.
std::optional<Diagnostic> ParseDiagnosticLine(const std::string& line);

// True when this process's parent asked for structured diagnostics ($NHMS_DIAGNOSTICS=line).
bool StructuredDiagnosticsRequested();

// What a child writes, taken in chunks as they come: every other line is relayed to `relay` as
// it completes, the diagnostic is kept as the value it is.
class DiagnosticReader {
 public:
  explicit DiagnosticReader(std::FILE* relay) : relay_(relay) {}
  void Take(const std::string& chunk);
  // After the child's last chunk: relays what is left of an unfinished line.
  void Finish();
  const std::optional<Diagnostic>& diagnostic() const { return diagnostic_; }

 private:
  std::FILE* relay_;
  std::string partial_;  // a line not yet ended
  std::optional<Diagnostic> diagnostic_;
};

}  // namespace nhms
