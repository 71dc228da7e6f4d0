// The Dask engine against the local one: the same small sweep on a LocalCluster of two worker
// processes and on this process's threads gives the same rows, bit for bit.

#include <string>

#include <gtest/gtest.h>

#include "nhms/sweep/python_program.h"

#include "support/background_program.h"
#include "support/read_file.h"
#include "support/temp_dir.h"

namespace nhms::test {
namespace {

constexpr char kSmallSweep[] =
    "controllers: [casc-lugre]\n"
    "grid:\n"
    "  mass: {factor: [1, 2]}\n"
    "  bulk_modulus: {factor: [0.5, 1.5]}\n";

TEST(DaskEngine, RowsAreThoseOfTheLocalEngineBitForBit) {
  const ProgramResult import =
      RunToEnd(PythonInterpreter(), {"-c", "import distributed"}, {}, std::chrono::seconds(60));
  ASSERT_EQ(import.exit_code(), 0)
      << PythonInterpreter() << " cannot import distributed (Debian's python3-distributed; "
      << "scripts/setup installs it): " << import.err;

  const TempDir dir;
  const std::string spec = dir.Write("spec.yaml", kSmallSweep);
  const auto sweep = [&](const std::string& name, std::vector<std::string> engine) {
    std::vector<std::string> args = {spec,
                                     "--duration",
                                     "0.5",
                                     "--csv",
                                     dir.Path(name + ".csv"),
                                     "--jsonl",
                                     dir.Path(name + ".jsonl")};
    args.insert(args.end(), engine.begin(), engine.end());
    const ProgramResult run = RunToEnd(BinPath("nhms-sweep"), args, {}, std::chrono::seconds(180));
    EXPECT_EQ(run.exit_code(), 0) << name << ": " << run.err;
  };
  sweep("local", {"--jobs", "2"});
  sweep("dask", {"--engine", "dask", "--jobs", "2"});
  const std::string csv = ReadFile(dir.Path("local.csv"));
  EXPECT_NE(csv.find("mass x2, bulk_modulus x1.5"), std::string::npos) << csv;
  EXPECT_EQ(csv, ReadFile(dir.Path("dask.csv")));
  EXPECT_EQ(ReadFile(dir.Path("local.jsonl")), ReadFile(dir.Path("dask.jsonl")));
}

}  // namespace
}  // namespace nhms::test
