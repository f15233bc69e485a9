#include "core/provenance.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <string>
#include <thread>

namespace asymov {
namespace {

// The value of the first line of `file` that starts with `key` (after its colon), trimmed.
std::string procField(const char* file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string v = line.substr(colon + 1);
    v.erase(0, v.find_first_not_of(" \t"));
    v.erase(v.find_last_not_of(" \t") + 1);
    return v;
  }
  return {};
}

}  // namespace

Provenance Provenance::current() {
  Provenance p;
  p.commit = buildCommit();
  std::string cpu = procField("/proc/cpuinfo", "model name");
  if (cpu.empty()) cpu = "unknown processor";
  std::replace(cpu.begin(), cpu.end(), ',', ' ');  // one CSV field
  p.machine = cpu + fmt::format(", {} cores", std::max(1u, std::thread::hardware_concurrency()));
  const std::string mem = procField("/proc/meminfo", "MemTotal");  // "24600000 kB"
  if (!mem.empty()) p.machine += fmt::format(", {:.0f} GiB", std::stod(mem) / (1024.0 * 1024.0));
  return p;
}

std::string Provenance::line() const { return "asymov at commit " + commit + " on " + machine; }

}  // namespace asymov
