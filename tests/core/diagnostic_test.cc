// Diagnostics as values: the structured line a child writes on $NHMS_DIAGNOSTICS=line, read back
// by its parent as the exit code, program and message, every other line relayed as it was.

#include "nhms/core/diagnostic.h"

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "nhms/core/errors.h"

#include "support/background_program.h"

namespace nhms {
namespace {

// What a DiagnosticReader relays, read back from its stream.
std::string Relayed(std::FILE* stream) {
  std::rewind(stream);
  std::string out;
  for (int c; (c = std::fgetc(stream)) != EOF;) out += static_cast<char>(c);
  return out;
}

TEST(Diagnostic, TheLineReadsBackAsTheValueItWas) {
  const Diagnostic d{kExitBadInput, "nhms-sim", "NHMS_SENSOR: another sim: \tfar (x)"};
  const std::string line = DiagnosticLine(d);
  ASSERT_EQ(line.back(), '\n');
  const auto back = ParseDiagnosticLine(line.substr(0, line.size() - 1));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->code, kExitBadInput);
  EXPECT_EQ(back->program, "nhms-sim");
  EXPECT_EQ(back->message, d.message);
  EXPECT_EQ(back->Text(), "nhms-sim: " + d.message);
}

TEST(Diagnostic, OtherLinesAreNoDiagnostic) {
  for (const char* line : {"nhms-sim: t=1.2 s: state not finite", "nhms-diagnostic x nhms-sim\tm",
                           "nhms-diagnostic 2 nhms-sim m", "nhms-diagnostic  nhms-sim\tm",
                           "nhms-diagnostic 1234 p\tm", ""}) {
    EXPECT_FALSE(ParseDiagnosticLine(line).has_value()) << line;
  }
}

TEST(Diagnostic, TheReaderRelaysNotesAndKeepsTheDiagnosticAcrossChunks) {
  std::FILE* relay = std::tmpfile();
  ASSERT_NE(relay, nullptr);
  DiagnosticReader reader(relay);
  const std::string said =
      "nhms-sim: a note\n" +
      DiagnosticLine({kExitFault, "nhms-sim", "t=0.5 s: lockstep peer silent"}) +
      "a last line without its newline";
  for (std::size_t at = 0; at < said.size(); at += 7) reader.Take(said.substr(at, 7));
  EXPECT_FALSE(reader.diagnostic() == std::nullopt);
  EXPECT_EQ(Relayed(relay), "nhms-sim: a note\n");
  reader.Finish();
  EXPECT_EQ(Relayed(relay), "nhms-sim: a note\na last line without its newline\n");
  ASSERT_TRUE(reader.diagnostic().has_value());
  EXPECT_EQ(reader.diagnostic()->code, kExitFault);
  EXPECT_EQ(reader.diagnostic()->message, "t=0.5 s: lockstep peer silent");
  std::fclose(relay);
}

// A program asked for it writes its refusal as the structured line, else as a person reads it.
TEST(Diagnostic, AProgramWritesItsRefusalAsAskedFor) {
  const test::ProgramResult plain = test::RunToEnd(test::BinPath("nhms-sim"), {"--rate", "-1"});
  EXPECT_EQ(plain.exit_code(), kExitBadInput);
  EXPECT_EQ(plain.err.rfind("nhms-sim: --rate ", 0), 0u) << plain.err;
  EXPECT_EQ(plain.err.find('\n'), plain.err.size() - 1) << plain.err;
  const test::ProgramResult structured = test::RunToEnd(
      test::BinPath("nhms-sim"), {"--rate", "-1"}, {std::string(kDiagnosticsVariable) + "=line"});
  EXPECT_EQ(structured.exit_code(), kExitBadInput);
  ASSERT_FALSE(structured.err.empty());
  const auto d = ParseDiagnosticLine(structured.err.substr(0, structured.err.size() - 1));
  ASSERT_TRUE(d.has_value()) << structured.err;
  EXPECT_EQ(d->code, kExitBadInput);
  EXPECT_EQ(d->Text() + "\n", plain.err);
}

}  // namespace
}  // namespace nhms
