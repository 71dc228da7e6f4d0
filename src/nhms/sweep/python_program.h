#pragma once
// The project's Python scripts run by Debian's interpreter, found when the build was configured
// (where python3-matplotlib and python3-distributed are installed; a python3 earlier on PATH,
// such as a pyenv one, may have neither). NHMS_PYTHON overrides it.

#include <string>
#include <vector>

namespace nhms {

std::string PythonInterpreter();

// Runs `python script args...` to its end with stderr into stderr_path, stdin and stdout
// inherited; its exit code (-1 if a signal ended it). RuntimeFault if it cannot start.
int RunPythonScript(const std::string& script, const std::vector<std::string>& args,
                    const std::string& stderr_path);

// The last non-empty line of a file ("" if none), e.g. what a failed script said last.
std::string LastLine(const std::string& path);

}  // namespace nhms
