#pragma once
// plan.txt of `asymov solve --out`: the hybrid plan in the IPC plan format, which
// `asymov validate-plan` and other planners' validators read. One grounded action a line, then
// "; cost = N (unit cost)" (every action of the hybrid plan costs 1).
#include <filesystem>
#include <string>
#include <vector>

namespace asymov::post {

// `actions` are the plan's grounded actions, "(goto forklift-1 a b transit)".
std::string planFileText(const std::vector<std::string>& actions);
// Writes planFileText(actions) to `path`; throws InputError naming the file when it cannot.
void writePlanFile(const std::filesystem::path& path, const std::vector<std::string>& actions);

}  // namespace asymov::post
