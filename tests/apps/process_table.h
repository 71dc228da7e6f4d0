#pragma once
// The process table as /proc shows it, to check that no child of a program outlives it.

#include <vector>

#include <sys/types.h>

namespace nhms::test {

// The processes whose parent is `parent`, and whether one still exists (a zombie counts as gone).
std::vector<pid_t> ChildrenOf(pid_t parent);
bool ProcessAlive(pid_t pid);

}  // namespace nhms::test
