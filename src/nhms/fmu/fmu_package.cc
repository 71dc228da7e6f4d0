#include "nhms/fmu/fmu_package.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "nhms/core/errors.h"
#include "nhms/core/whole_steps.h"
#include "nhms/fmu/model_description.h"
#include "nhms/fmu/zip_archive.h"
#include "nhms/plant/plant.h"

namespace nhms {
namespace {

std::string ReadBytes(const std::filesystem::path& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read " + what);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

void PackFmu(const std::string& model_path, const std::string& fmu_path,
             const std::string& binaries_dir) {
  const std::unique_ptr<Plant> plant = Plant::FromFile(model_path);
  const std::string model_text = ReadBytes(model_path, "the model file");
  const double step_s =
      WholeSteps(kFmuDefaultStepS, plant->timestep()) ? kFmuDefaultStepS : plant->timestep();

  const std::filesystem::path binaries(binaries_dir);
  const std::string library = std::string(kFmuModelIdentifier) + ".so";
  if (!std::filesystem::is_regular_file(binaries / library)) {
    throw InputError(binaries_dir + ": no " + library +
                     " (the FMU's library: build the target "
                     "nhms_fmu_binary, or install nhms)");
  }
  std::vector<ZipMember> members = {
      {"modelDescription.xml", ModelDescriptionXml(*plant, model_text, step_s, kFmuDefaultStopS)},
      {std::string("resources/") + kFmuModelResource, model_text}};
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(binaries)) {
    // The unversioned link to the core is for linking only; the loader asks for its soname.
    if (entry.is_regular_file() && !entry.is_symlink()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());  // the same archive, byte for byte, from the same inputs
  for (const std::filesystem::path& file : files) {
    members.push_back(
        {"binaries/linux64/" + file.filename().string(), ReadBytes(file, "a library of the FMU")});
  }
  WriteZipArchive(fmu_path, members);
}

std::string FmuBinariesDirFor(const std::string& program_path) {
  const std::filesystem::path program = std::filesystem::weakly_canonical(program_path);
  return (program.parent_path().parent_path() / NHMS_INSTALL_LIBDIR / "nhms" / "fmu" / "linux64")
      .string();
}

}  // namespace nhms
