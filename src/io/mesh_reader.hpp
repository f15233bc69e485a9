#pragma once
// Readers for triangle meshes: STL (ascii and binary) and Wavefront OBJ (vertices and faces;
// polygons are split into triangle fans; texture coordinates, normals, groups and materials are
// ignored). Identical vertices are merged. Every problem throws asymov::InputError naming the
// file, and the line for text formats.
#include <filesystem>
#include <string>
#include <string_view>

#include "geometry/shape.hpp"

namespace asymov::io {

// By extension: .stl or .obj (any case).
geometry::TriangleMesh readMesh(const std::filesystem::path& file);
geometry::TriangleMesh readStl(const std::filesystem::path& file);
geometry::TriangleMesh readObj(const std::filesystem::path& file);

// From memory; `name` is the file name used in messages and stored as the mesh's source.
// parseStl tells binary from ascii by the size a binary file of its triangle count would have.
geometry::TriangleMesh parseStl(std::string_view bytes, const std::string& name);
geometry::TriangleMesh parseObj(std::string_view text, const std::string& name);

}  // namespace asymov::io
