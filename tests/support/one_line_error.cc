#include "support/one_line_error.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace nhms::test {

void ExpectOneLineError(const ProgramResult& run, const std::string& program, int code,
                        const std::vector<std::string>& fragments) {
  EXPECT_EQ(run.exit_code(), code) << run.err;
  EXPECT_EQ(run.err.rfind(program + ": ", 0), 0u) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  for (const std::string& fragment : fragments) {
    EXPECT_NE(run.err.find(fragment), std::string::npos)
        << "stderr lacks '" << fragment << "': " << run.err;
  }
}

}  // namespace nhms::test
