#pragma once
// Loads a world file (YAML, format described in docs/world-format.md) into a geometry::World.
// Every problem (syntax, unknown or missing key, wrong type, bad value, unknown name, missing
// mesh file, duplicate name) throws asymov::InputError with the file and line.
#include <filesystem>
#include <memory>
#include <string>

#include "geometry/world.hpp"

namespace asymov::io {

std::shared_ptr<const geometry::World> loadWorld(const std::filesystem::path& file);

// From a string: `fileName` is used in messages, relative mesh paths are resolved in `baseDir`.
std::shared_ptr<const geometry::World> loadWorldFromString(const std::string& text, const std::string& fileName,
                                                           const std::filesystem::path& baseDir = {});

}  // namespace asymov::io
