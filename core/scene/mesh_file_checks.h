#pragma once
// Checks of a mesh file's own structure, made on the raw file before assimp reads it.
// assimp 5.2 reads some damaged files without a word and changes the geometry: it clamps an
// OFF face's vertex index past the vertex count to the last vertex, keeps the first 3
// vertices of an ASCII STL facet with 4, keeps the facets of an ASCII STL cut off before
// its `endsolid`, reads a PLY face list declaring 255 indices from a line holding 3 (the
// rest become vertex 0), and point-reflects a COLLADA mesh whose <unit meter> is negative.
// Other damage it reports in words that do not say what is wrong ("Failed to determine STL
// storage representation" for a binary STL whose triangle count disagrees with its size)
// or not at all (std::bad_alloc for a PLY header declaring 4e9 vertices).
//
// Each check reads one format as its specification defines it and throws InputError
// naming the file, and the line where the damage is for a text format, on the first
// damage found; a file that passes is one assimp reads as the file means it. Elements
// (facets, faces, vertices) are counted from 1 in the messages; vertex indices are given
// as the file writes them (0-based in OFF and PLY). The checks read the file once, in
// linear time, keeping one line (or one element) in memory.

#include <filesystem>

namespace nudge {

/// Runs the check of the file's format, chosen as assimp 5.2 chooses its reader: by the
/// extension (.stl, .off, .ply, .dae, any case), and a file whose first line is `ply` is
/// checked as a PLY whatever its name. A file of another format is not checked here.
void CheckMeshFile(const std::filesystem::path& file);

/// STL: a binary file is 84 + 50 n bytes for the n triangles its header declares; an ASCII
/// one (starting with `solid`, no NUL byte in its first 512 bytes) has exactly 3 `vertex`
/// lines of 3 numbers in every facet, closes every facet with `endfacet` and every solid
/// with `endsolid`, and holds nothing but solids.
void CheckStlFile(const std::filesystem::path& file);

/// OFF: the optional [ST][C][N][4][n]OFF keyword, a counts line of three integers
/// (vertices, faces, edges), that many vertex lines of at least 3 numbers (fewer in nOFF),
/// then that many face lines `k i1 .. ik` with 1 <= k <= 9 (assimp drops longer faces),
/// k indices on the line, each below the vertex count, and nothing after the faces.
/// Blank lines and `#` comments are allowed between lines, as assimp skips them.
void CheckOffFile(const std::filesystem::path& file);

/// PLY: a header of `ply`, `format ascii|binary_little_endian|binary_big_endian 1.0`,
/// `comment` / `obj_info` lines, `element NAME COUNT` and `property TYPE NAME` /
/// `property list TYPE TYPE NAME` lines with the spec's types, ended by `end_header`;
/// element counts the rest of the file can hold; each ASCII element on its own line with
/// exactly the values its properties take, each binary element whole; face
/// vertex_indices below the vertex count; nothing after the last element.
void CheckPlyFile(const std::filesystem::path& file);

/// COLLADA: every <unit meter="..."> is a positive, finite number (assimp multiplies it
/// into the root transform, so a negative one reflects the mesh through the origin and
/// zero collapses it).
void CheckColladaFile(const std::filesystem::path& file);

}  // namespace nudge
