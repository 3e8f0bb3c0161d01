#pragma once
// STL files, ASCII and binary, read into a triangle soup (three corners per triangle, in the
// file's order and units; the normals stored in the file are ignored, the corner order defines
// the orientation).
//
// Binary: an 80-byte header, a little-endian uint32 triangle count n, then n records of 50 bytes
// (normal, three corners as 3 x 3 float32, a 2-byte attribute): the file is binary exactly when
// its size is 84 + 50 n. Otherwise it must be ASCII, starting with `solid`:
//   solid <name>
//     facet normal nx ny nz
//       outer loop
//         vertex x y z      (three times)
//       endloop
//     endfacet
//   ...
//   endsolid <name>
// Everything wrong is a CaseError of one line naming the file (and, for ASCII, the line): a
// missing or unreadable file, a binary size that disagrees with its count, a syntax error, a
// coordinate that is not a finite number, no triangle at all.
#include "core/vec3.hpp"

#include <array>
#include <string>
#include <vector>

namespace wetdem::io {

[[nodiscard]] std::vector<std::array<Vec3, 3>> read_stl(const std::string& path);

/// Writes a binary STL (float32 corners, zero normals and attributes), e.g. for generated
/// meshes and tests.
void write_binary_stl(const std::string& path, const std::vector<std::array<Vec3, 3>>& triangles);

}  // namespace wetdem::io
