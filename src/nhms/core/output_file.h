#pragma once
// Where a program writes (docs/interfaces.md, "Outputs"): an output never replaces one of the
// run's inputs, and a file appears at its path only complete. Each output is checked up front
// (CheckOutputPath: exit 2 before any work), written under a temporary name in its own directory
// and renamed onto its path when every byte is written and flushed (OutputFile::Commit: a failed
// write is a fault, exit 3); a run that fails leaves the file that was there before untouched.

#include <cstdio>
#include <string>
#include <vector>

namespace nhms {

// A file a program reads, named for messages by its flag ("--model", "LOG").
struct NamedPath {
  std::string flag;
  std::string path;
};

// InputError "FLAG PATH: ..." unless `output` can be written: its path is a regular file or
// nothing yet (a device or pipe would be replaced by the rename), its directory exists and is
// writable, and it is none of `inputs` by identity (device and inode: a
// link or "./x" is the same file) nor, by its absolute path, one of `other_outputs`.
void CheckOutputPath(const NamedPath& output, const std::vector<NamedPath>& inputs,
                     const std::vector<NamedPath>& other_outputs = {});

// The same files by identity (both exist and have the same device and inode).
bool SameFile(const std::string& a, const std::string& b);

class OutputFile {
 public:
  // Creates the temporary file ".NAME.XXXXXX" beside `path` (mode 0666 less the umask, as a
  // plain create would). RuntimeFault naming the path when it cannot.
  explicit OutputFile(const std::string& path);
  ~OutputFile();  // removes the temporary file unless committed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  // The temporary file, open for writing.
  std::FILE* stream() { return stream_; }
  // For a writer that opens files by name (lcm::LogFile): the temporary file's path.
  const std::string& temporary_path() const { return temporary_; }
  const std::string& path() const { return path_; }

  // Flushes and closes the temporary file, then renames it onto path(). RuntimeFault "PATH:
  // writing the output failed: REASON" when any write, the flush, the close or the rename failed
  // (the temporary file is removed, a file at path() is left as it was).
  void Commit();

 private:
  std::string path_;
  std::string temporary_;
  std::FILE* stream_ = nullptr;
  bool committed_ = false;
};

// Every program's last act (RunProgram): stdout flushed and checked. RuntimeFault "stdout:
// writing the output failed: REASON" when a write to it failed (e.g. a full disk, /dev/full).
void FinishStdout();

}  // namespace nhms
