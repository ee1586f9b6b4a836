# Damaged meshes assimp 5.2 read without a word, changing the geometry, or reported in
# words that did not say what is wrong (issue 18, point 5): each is now refused naming
# the file and, for a text format, the line (core/scene/mesh_file_checks.h). Exec'd by
# make_cases.py with its names (mesh_case, case, edit, V, F, box_binary_stl, ...) in scope.


def box_ascii_stl(facets=None, vertices_of=None, end=True):
    """The unit cube as an ASCII STL: 7 lines a facet after the `solid` line, so facet k
    (from 1) begins on line 7 k - 5; vertices_of(k, corners) may change a facet's corners."""
    out = "solid cube\n"
    for k, f in enumerate(F[:facets] if facets is not None else F, start=1):
        corners = [V[i - 1] for i in f]
        if vertices_of is not None:
            corners = vertices_of(k, corners)
        out += " facet normal 0 0 0\n  outer loop\n"
        out += "".join("   vertex %g %g %g\n" % c for c in corners)
        out += "  endloop\n endfacet\n"
    return out + ("endsolid cube\n" if end else "")


def box_off(faces=None):
    """The unit cube as an OFF: the counts on line 2, vertex k (from 0) on line k + 3, face
    k (from 1) on line k + 10."""
    faces = [tuple(i - 1 for i in f) for f in F] if faces is None else faces
    return ("OFF\n%d %d 0\n" % (len(V), len(faces)) + "".join("%g %g %g\n" % v for v in V) +
            "".join("%d %s\n" % (len(f), " ".join(str(i) for i in f)) for f in faces))


def box_ascii_ply(face_lines=None, vertex_count=None):
    """The unit cube as an ASCII PLY: a 9-line header, vertex k (from 1) on line 9 + k, face
    k (from 1) on line 17 + k."""
    faces = face_lines or ["3 %d %d %d" % tuple(i - 1 for i in f) for f in F]
    return ("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nelement face %d\nproperty list uchar int vertex_indices\n"
            "end_header\n" % (len(V) if vertex_count is None else vertex_count, len(faces)) +
            "".join("%g %g %g\n" % v for v in V) + "".join(l + "\n" for l in faces))


def octahedron_dae(meter):
    """tests/data/meshes/unit_only.dae (an octahedron in inches) with another <unit meter>,
    which is on its line 5."""
    with open(os.path.join(HERE, "..", "meshes", "unit_only.dae")) as f:
        text = f.read()
    assert text.count('meter="0.0254"') == 1
    return text.replace('meter="0.0254"', meter)


# COLLADA: assimp multiplies <unit meter> into the root transform; -1 point-reflects the
# cube (and nudge's undoing of the unit, by the transform's column norm, cannot see it).
mesh_case("mesh_collada_negative_unit", "a COLLADA <unit meter=\"-1\">", "reflected.dae",
          octahedron_dae('meter="-1"'),
          '{dir}/reflected.dae:5: COLLADA <unit meter="-1">: the unit must be a positive, finite '
          'number of meters (assimp would reflect the mesh through the origin)')
mesh_case("mesh_collada_zero_unit", "a COLLADA <unit meter=\"0\">", "flat.dae",
          octahedron_dae("meter='0'"),
          '{dir}/flat.dae:5: COLLADA <unit meter="0">: the unit must be a positive, finite number')
mesh_case("mesh_collada_unit_not_a_number", "a COLLADA <unit meter=\"one\">", "word.dae",
          octahedron_dae('meter = "one"'),
          '{dir}/word.dae:5: COLLADA <unit meter="one">: the unit must be a positive, finite number')

# OFF: assimp clamps an index past the vertex count to the last vertex, and drops faces of
# more than 9 vertices.
mesh_case("mesh_off_index_past_vertex_count", "an OFF face using vertex 9 of 8", "box.off",
          box_off([tuple(i - 1 for i in f) for f in F[:2]] + [(0, 4, 9)] +
                  [tuple(i - 1 for i in f) for f in F[3:]]),
          "{dir}/box.off:13: OFF: face 3 uses vertex 9 but the file has 8 vertices (numbered 0 to 7)")
mesh_case("mesh_off_face_of_ten_vertices", "an OFF face of 10 vertices, which assimp drops",
          "ten.off", box_off([tuple(i - 1 for i in f) for f in F] + [(0, 1, 2, 3, 0, 1, 2, 3, 0, 1)]),
          "{dir}/ten.off:23: OFF: face 13 has 10 vertices; assimp reads OFF faces of at most 9")
mesh_case("mesh_off_more_faces_than_declared", "an OFF holding 12 faces, its header saying 6",
          "short.off", box_off().replace("8 12 0", "8 6 0"),
          "{dir}/short.off:17: OFF: data after the 6 faces the header declares")

# PLY: a list count of 255 with 3 values read 255 indices (the missing ones vertex 0); a
# header declaring 4e9 vertices made assimp allocate them (std::bad_alloc).
mesh_case("mesh_ply_list_count_past_its_values", "an ASCII PLY face list counting 255 holding 3",
          "count.ply", box_ascii_ply(["255 0 2 1"] + ["3 %d %d %d" % tuple(i - 1 for i in f) for f in F[1:]]),
          "{dir}/count.ply:18: PLY: face 1 of 12: list vertex_indices declares 255 values but the "
          "line holds 3")
mesh_case("mesh_ply_four_billion_vertices", "a PLY header declaring 4e9 vertices", "huge.ply",
          box_ascii_ply(vertex_count=4000000000),
          "{dir}/huge.ply:3: PLY: the header declares 4000000000 vertex elements, which take at "
          "least 6 bytes each, but the file holds")
mesh_case("mesh_ply_two_faces_on_one_line", "an ASCII PLY with two faces on one line",
          "joined.ply", box_ascii_ply(["3 0 2 1 3 0 3 2"] + ["3 %d %d %d" % tuple(i - 1 for i in f) for f in F[2:]]),
          "{dir}/joined.ply:18: PLY: face 1 of 11: the line holds 8 values, its properties take 4")

# ASCII STL: assimp keeps the first 3 vertices of a facet with 4, and keeps the facets
# before the cut of a file without `endsolid`, noting only that the mesh is open.
mesh_case("mesh_stl_facet_of_four_vertices", "an ASCII STL facet with 4 vertices", "four.stl",
          box_ascii_stl(vertices_of=lambda k, c: c + [(0.5, 0.5, 0.5)] if k == 3 else c),
          "{dir}/four.stl:16: ASCII STL: facet 3 has 4 vertices; an STL facet is a triangle of "
          "exactly 3")
mesh_case("mesh_stl_facet_of_two_vertices", "an ASCII STL facet with 2 vertices", "two.stl",
          box_ascii_stl(vertices_of=lambda k, c: c[:2] if k == 5 else c),
          "{dir}/two.stl:30: ASCII STL: facet 5 has 2 vertices")
mesh_case("mesh_stl_without_endsolid", "an ASCII STL cut after 6 of its 12 facets, no endsolid",
          "cut.stl", box_ascii_stl(facets=6, end=False),
          "{dir}/cut.stl:1: ASCII STL: the solid begun here has no `endsolid`: the file ends "
          "after 6 facets")
mesh_case("mesh_stl_cut_inside_a_facet", "an ASCII STL cut inside its 7th facet", "cutfacet.stl",
          "\n".join(box_ascii_stl().split("\n")[:46]) + "\n",
          "{dir}/cutfacet.stl:44: ASCII STL: the file ends inside facet 7")
mesh_case("mesh_stl_vertex_not_a_number", "an ASCII STL vertex with a word for a coordinate",
          "word.stl", box_ascii_stl().replace("vertex 1 1 0", "vertex 1 one 0", 1),
          '{dir}/word.stl:5: ASCII STL: a vertex needs 3 numbers x y z on its line, got "one"')

# Binary STL: a size that is not 84 + 50 n for the header's n made assimp say "Failed to
# determine STL storage representation".
mesh_case("mesh_binary_stl_count_disagrees_with_size",
          "a binary STL declaring 12 triangles holding 11 and a half", "short.stl",
          box_binary_stl()[:-25],
          "{dir}/short.stl: binary STL: the header declares 12 triangles, so the file should have "
          "84 + 50 x 12 = 684 bytes, but it has 659")
mesh_case("mesh_binary_stl_too_short", "a 40-byte file named .stl", "tiny.stl", b"\x01" * 40,
          "{dir}/tiny.stl: not an STL file: 40 bytes, too short for a binary STL")

# A symbolic link loop said "no such file". git checkouts do not all keep symbolic links,
# so the test makes the ones symlinks.txt lists in a copy of the case folder
# (tests/tools/bad_input_test.cpp).
mesh_case("mesh_symlink_loop", "a mesh path that is a loop of symbolic links", "loop.stl",
          None, "{dir}/loop.stl: cannot read mesh: too many levels of symbolic links")
CASES[-1][2]["symlinks.txt"] = "loop.stl -> loop2.stl\nloop2.stl -> loop.stl\n"
mesh_case("mesh_symlink_to_nothing", "a mesh path that is a symbolic link to a missing file",
          "dangling.stl", None,
          '{dir}/dangling.stl: cannot read mesh: it is a symbolic link to "gone.stl", which does '
          "not exist")
CASES[-1][2]["symlinks.txt"] = "dangling.stl -> gone.stl\n"
