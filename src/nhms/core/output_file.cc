#include "nhms/core/output_file.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

#include "nhms/core/errors.h"

namespace nhms {
namespace {

namespace fs = std::filesystem;

std::string DirectoryOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

// The absolute path with "." and ".." resolved as far as the file system has them.
fs::path Normal(const std::string& path) {
  std::error_code error;
  fs::path normal = fs::weakly_canonical(fs::absolute(path), error);
  return error ? fs::absolute(path).lexically_normal() : normal;
}

std::string Reason(int error) { return std::strerror(error); }

// The file a path names: through a symbolic link, so the rename replaces the file it points to,
// not the link.
std::string ThroughLinks(const std::string& path) {
  std::error_code error;
  if (!fs::is_symlink(path, error)) return path;
  const fs::path target = fs::canonical(path, error);
  return error ? path : target.string();
}

}  // namespace

bool SameFile(const std::string& a, const std::string& b) {
  struct stat sa {
  }, sb{};
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}

void CheckOutputPath(const NamedPath& output, const std::vector<NamedPath>& inputs,
                     const std::vector<NamedPath>& other_outputs) {
  const std::string named = output.flag + " " + output.path;
  if (output.path.empty()) throw InputError(output.flag + ": the path is empty");
  for (const NamedPath& input : inputs) {
    if (!input.path.empty() && SameFile(input.path, output.path)) {
      throw InputError(named + " is the " + input.flag + " file " + input.path +
                       ": writing it would destroy the input");
    }
  }
  for (const NamedPath& other : other_outputs) {
    if (!other.path.empty() &&
        (SameFile(other.path, output.path) || Normal(other.path) == Normal(output.path))) {
      throw InputError(named + " is also the " + other.flag + " output: give each its own file");
    }
  }
  struct stat st {};
  if (::stat(output.path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(named + ": is a directory, not a file");
    // A device or a pipe would be replaced by the renamed file, not written to.
    if (!S_ISREG(st.st_mode)) {
      throw InputError(named +
                       ": not a regular file (a device or a pipe): an output is written "
                       "as a new file and renamed onto its path");
    }
  }
  const std::string dir = DirectoryOf(output.path);
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw InputError(named + ": cannot write: the directory " + dir + " does not exist");
  }
  // Written as a new file beside it, then renamed: the directory must take new files.
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw InputError(named + ": cannot write in the directory " + dir + ": " + Reason(errno));
  }
}

OutputFile::OutputFile(const std::string& path) : path_(ThroughLinks(path)) {
  const fs::path target(path_);
  temporary_ =
      (fs::path(DirectoryOf(path_)) / ("." + target.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(temporary_.data());
  if (fd < 0) {
    throw RuntimeFault(path_ + ": cannot create the output beside it: " + Reason(errno));
  }
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  stream_ = ::fdopen(fd, "w");
  if (stream_ == nullptr) {
    const int error = errno;
    ::close(fd);
    ::unlink(temporary_.c_str());
    throw RuntimeFault(path_ + ": cannot write the output: " + Reason(error));
  }
}

OutputFile::~OutputFile() {
  if (committed_) return;
  if (stream_ != nullptr) std::fclose(stream_);
  ::unlink(temporary_.c_str());
}

void OutputFile::Commit() {
  errno = 0;
  const bool failed_before = std::ferror(stream_) != 0;
  int error = errno;
  const bool flushed = std::fflush(stream_) == 0;
  if (!flushed) error = errno;
  const bool closed = std::fclose(stream_) == 0;
  if (!closed && error == 0) error = errno;
  stream_ = nullptr;
  if (failed_before || !flushed || !closed) {
    ::unlink(temporary_.c_str());
    committed_ = true;  // nothing left to remove
    throw RuntimeFault(path_ + ": writing the output failed: " +
                       (error != 0 ? Reason(error) : std::string("a write failed")));
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    error = errno;
    ::unlink(temporary_.c_str());
    committed_ = true;
    throw RuntimeFault(path_ + ": writing the output failed: cannot rename " + temporary_ +
                       " onto it: " + Reason(error));
  }
  committed_ = true;
}

void FinishStdout() {
  errno = 0;
  std::cout.flush();  // synced with stdio: flushes stdout, which sets errno when it fails
  const bool cout_failed = !std::cout;
  int error = errno;
  const bool flush_failed = std::fflush(stdout) != 0;
  if (error == 0) error = errno;
  if (cout_failed || flush_failed || std::ferror(stdout) != 0) {
    throw RuntimeFault("stdout: writing the output failed: " +
                       (error != 0 ? Reason(error) : std::string("a write failed")));
  }
}

}  // namespace nhms
