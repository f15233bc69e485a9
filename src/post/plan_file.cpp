#include "post/plan_file.hpp"

#include <fstream>

#include "core/error.hpp"

namespace asymov::post {

std::string planFileText(const std::vector<std::string>& actions) {
  std::string out;
  for (const auto& line : actions) out += line + "\n";
  out += "; cost = " + std::to_string(actions.size()) + " (unit cost)\n";
  return out;
}

void writePlanFile(const std::filesystem::path& path, const std::vector<std::string>& actions) {
  std::ofstream f(path);
  f << planFileText(actions);
  if (!f) throw InputError(SourceLocation{path.string(), 0, 0}, "cannot write the plan");
}

}  // namespace asymov::post
