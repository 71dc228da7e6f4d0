#pragma once
// Where the programs find the project's default files (models/, config/, scripts/): below the
// working directory when run from a checkout, beside an installed program
// (<prefix>/share/nhms), else in the source tree they were built from.

#include <string>

namespace nhms {

// `relative` (e.g. "models/nhms.xml") under the working directory if it exists there, else under
// the directory UseProjectFilesFrom named, else under <prefix>/share/nhms for a program installed
// in <prefix>/bin, else under the source tree. The result may not exist; opening it
// reports that.
std::string ProjectFile(const std::string& relative);

// For a library loaded by a program that is not nhms's (the Python module, whose interpreter lives
// elsewhere): the directory holding its own copy of models/, config/ and scripts/.
void UseProjectFilesFrom(const std::string& directory);

}  // namespace nhms
