#pragma once
// Reading a links file (YAML, docs/links-format.md) and checking it against the World and the
// PDDL domain and problem it names. Every problem throws asymov::InputError: with the links
// file's line and column for what the YAML says, with the PDDL file's location for a fact of the
// problem that contradicts the links.
//
//   auto problem = io::loadLinkedProblem("examples/forklifts/problem1.links.yaml");
//   for (const auto& p : problem.links.positionsOf("forklift-1")) ...
#include <filesystem>
#include <memory>
#include <string>

#include "geometry/world.hpp"
#include "io/links.hpp"
#include "pddl/ast.hpp"

namespace asymov::io {

// Parses the file: structure, keys, types and values. Names are not resolved (validateLinks
// does that); the world, domain and problem paths are resolved against the file's folder.
Links loadLinks(const std::filesystem::path& file);
Links loadLinksFromString(const std::string& text, const std::string& fileName,
                          const std::filesystem::path& baseDir = {});

// Checks the links against the world and the PDDL, resolves every name to its world id, and adds
// the implicit entities (a PDDL robot or obj not listed under `entities` stands for the world
// robot or object of the same name). Throws InputError on the first inconsistency.
void validateLinks(Links& links, const std::shared_ptr<const geometry::World>& world, const pddl::Domain& domain,
                   const pddl::Problem& problem);

// Everything a hybrid problem needs, loaded and checked.
struct LinkedProblem {
  std::shared_ptr<const geometry::World> world;
  std::shared_ptr<const pddl::Domain> domain;
  std::shared_ptr<const pddl::Problem> problem;
  Links links;
};

// Reads the links file, then the world, domain and problem it names, then validateLinks.
LinkedProblem loadLinkedProblem(const std::filesystem::path& linksFile);

}  // namespace asymov::io
