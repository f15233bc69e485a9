#pragma once
// Generation of "basic" hybrid problems (geometry-only goals, aSyMov §3) from a short
// meta-description (format in docs/links-format.md, "Generating basic problems"): the PDDL
// domain (goto / pick / place over the fixed predicates), the problem (positions, compositions,
// paths, connections, initial and goal `on` facts) and the links file that ties them to the
// world. The output is checked with validateLinks before it is returned; every problem of the
// meta file throws InputError with its file:line:col.
#include <filesystem>
#include <string>

namespace asymov::io {

struct GeneratedProblem {
  // File contents, and where the meta file says to write them (resolved against its folder).
  std::string domain, problem, links;
  std::filesystem::path domainFile, problemFile, linksFile;
};

// The domain of generated problems: the basic one, or with stacking (`clear`, `under`,
// `on-static` and pick-from / place-on) when an object of the problem may rest on another;
// with `restingRules`, place-on also needs the static `(may-rest-on ?o ?u)` (a meta file's
// never-on); with `spots`, objects at a spot (a static surface that holds one object at a time, a
// meta file's `spots`) are taken and left by pick-at-spot and place-at-spot, which keep
// `(spot-free ?s)`.
std::string basicDomainText();
std::string stackDomainText(bool restingRules = false, bool spots = false);

// Reads the meta file and the world it names, builds the three files and validates them.
GeneratedProblem generateBasicProblem(const std::filesystem::path& metaFile);

// Writes the three files (overwriting).
void writeGeneratedProblem(const GeneratedProblem& generated);

}  // namespace asymov::io
