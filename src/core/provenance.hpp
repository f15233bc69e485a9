#pragma once
// Where a measured figure comes from: the commit asymov was built from and the machine it ran
// on. `bench` and `bench-pddl` print both with every table and write both in every CSV row.
#include <string>

namespace asymov {

// The commit of the source tree at build time (cmake/build_info.cmake): a short hash, with
// "-modified" when tracked files differed from it; "unknown" when built without git.
const char* buildCommit();

struct Provenance {
  std::string commit;   // buildCommit()
  std::string machine;  // "<processor model>, <n> cores, <m> GiB" (no comma inside a part)
  // This build on this machine (the processor model from /proc/cpuinfo, the cores the process
  // may use, the memory from /proc/meminfo).
  static Provenance current();
  // "asymov at commit <commit> on <machine>"
  std::string line() const;
};

}  // namespace asymov
