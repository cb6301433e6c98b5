# Command-line tools against a corpus of bad inputs: exit code, a message that names the problem,
# and no output file left behind by a failed run (issue 6, Reliability).
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Included from test/Surface_map_topology/CMakeLists.txt. Each row below is one CTest test:
#
#   smt_tool_case(NAME TOOL EXIT MESSAGE FILES ARGS...)
#
#   NAME     test name (prefixed with tool_)
#   TOOL     CMake target of the tool; rows of a tool that is not built are skipped
#   EXIT     expected exit code: 0 success, 1 usage or input error, 2 no solution
#   MESSAGE  substring expected on stderr ('stdout:' / 'any:' in front: stdout / either stream)
#   FILES    '|'-separated paths that must not exist afterwards ('+' in front: must exist)
#   ARGS     the tool's arguments
#
# In FILES and ARGS, @WORK@ is the test's own empty folder (it holds a regular file 'blocker', so
# @WORK@/blocker/x is never writable, even for root) and @MESHES@ is CGAL's sample mesh folder
# (SMT_CGAL_MESH_DIR); rows that need it are skipped when it is unknown. A failed run must leave
# no file at all in @WORK@ (see run_tool_case.cmake).

set(_smt_tools_dir ${CMAKE_CURRENT_LIST_DIR})
set(_smt_tools_work ${CMAKE_CURRENT_BINARY_DIR}/tool_cases)
set(_smt_tools_skipped 0)

function(smt_tool_case name tool expect_exit message files)
  if(NOT TARGET ${tool})
    return()
  endif()
  string(JOIN "|" joined ${ARGN})
  if("${joined}|${files}" MATCHES "@MESHES@")
    if(NOT SMT_CGAL_MESH_DIR)
      math(EXPR n "${_smt_tools_skipped} + 1")
      set(_smt_tools_skipped ${n} PARENT_SCOPE)
      return()
    endif()
    string(REPLACE "@MESHES@" "${SMT_CGAL_MESH_DIR}" joined "${joined}")
    string(REPLACE "@MESHES@" "${SMT_CGAL_MESH_DIR}" files "${files}")
  endif()
  add_test(NAME tool_${name}
           COMMAND ${CMAKE_COMMAND}
                   "-DTOOL=$<TARGET_FILE:${tool}>"
                   "-DARGS=${joined}"
                   "-DEXPECT_EXIT=${expect_exit}"
                   "-DEXPECT_MESSAGE=${message}"
                   "-DFILES=${files}"
                   "-DWORK_DIR=${_smt_tools_work}/${name}"
                   -P ${_smt_tools_dir}/run_tool_case.cmake)
  set_tests_properties(tool_${name} PROPERTIES TIMEOUT 180 LABELS tools)
endfunction()

set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/data/bad)
set(MAPS ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_maps)
set(LAYOUTS ${CMAKE_CURRENT_SOURCE_DIR}/data/layouts)
set(TD ${_smt_tools_dir}/data)
set(TORUS ${TD}/torus_6x4.off)
set(TORUS_MAP ${TD}/torus_6x4.vtpm)
set(OCTA ${LAYOUTS}/octahedron.off)
set(TETRA ${LAYOUTS}/tetrahedron.off)
set(SPHERE @MESHES@/sphere.off)
set(SVG @WORK@/out.svg)

# --- every tool: --help and an unknown option -----------------------------------------------
foreach(t homology_basis infer_homology_map embed_layout homology_constrained_path dehn_twist_map
          functional_map_homology)
  smt_tool_case(${t}_help ${t} 0 "stdout:usage: ${t}" "" --help)
  smt_tool_case(${t}_unknown_option ${t} 1 "unknown option" "" --no-such-option)
endforeach()

# --- homology_basis: every file of data/bad/ and the usage errors ---------------------------
# name                           tool            exit message                                                                                   files       args
smt_tool_case(hb_bad_index_obj    homology_basis 1 "bad_index.obj:6: vertex index 9 out of range (file has 4 vertices)"                          ${SVG} ${BAD}/bad_index.obj --svg ${SVG})
smt_tool_case(hb_bad_index_off    homology_basis 1 "bad_index.off:8: vertex index 7 out of range [0, 4)"                                         ${SVG} ${BAD}/bad_index.off --svg ${SVG})
smt_tool_case(hb_degenerate_face  homology_basis 1 "degenerate_face.off: face 1 visits vertex 1 twice (degenerate face)"                         ${SVG} ${BAD}/degenerate_face.off --svg ${SVG})
smt_tool_case(hb_empty            homology_basis 1 "empty.off: file is empty"                                                                    ${SVG} ${BAD}/empty.off --svg ${SVG})
smt_tool_case(hb_flipped_face     homology_basis 1 "flipped_face.off: faces 1 and 3 both traverse edge (1, 3) in the same direction"             ${SVG} ${BAD}/flipped_face.off --svg ${SVG})
smt_tool_case(hb_inf_obj          homology_basis 1 "inf.obj: vertex 1 has a non-finite coordinate (inf 0 0)"                                     ${SVG} ${BAD}/inf.obj --svg ${SVG})
smt_tool_case(hb_nan              homology_basis 1 "nan.off: vertex 2 has a non-finite coordinate (nan 1 0)"                                     ${SVG} ${BAD}/nan.off --svg ${SVG})
smt_tool_case(hb_non_manifold_edge homology_basis 1 "non_manifold_edge.off: edge (0, 1) is shared by more than two faces (0, 1, 2): non-manifold edge" ${SVG} ${BAD}/non_manifold_edge.off --svg ${SVG})
smt_tool_case(hb_non_manifold_vertex homology_basis 1 "non_manifold_vertex.off: vertex 0 is non-manifold"                                         ${SVG} ${BAD}/non_manifold_vertex.off --svg ${SVG})
smt_tool_case(hb_not_a_mesh       homology_basis 1 "not_a_mesh.off:1: expected the OFF header, found 'This'"                                     ${SVG} ${BAD}/not_a_mesh.off --svg ${SVG})
smt_tool_case(hb_open_mesh        homology_basis 1 "mesh has 1 boundary cycle (first at vertex 0); homology basis needs a closed surface"        ${SVG} ${BAD}/open_tetrahedron.off --svg ${SVG})
smt_tool_case(hb_wrong_extension_xyz homology_basis 1 "points.xyz: unsupported mesh format 'xyz' (expected off, obj, ply or stl)"                 ${SVG} ${BAD}/points.xyz --svg ${SVG})
smt_tool_case(hb_truncated        homology_basis 1 "truncated.off: file ends after 3 of 4 vertices"                                              ${SVG} ${BAD}/truncated.off --svg ${SVG})
smt_tool_case(hb_two_components   homology_basis 1 "mesh has 2 connected components; homology basis needs a connected surface"                  ${SVG} ${BAD}/two_components.off --svg ${SVG})
# Genus 0 (isolated vertices ignored): an empty basis, exit 0.
smt_tool_case(hb_isolated_vertex homology_basis 0 "stdout:genus 0" "" ${BAD}/isolated_vertex.off)
smt_tool_case(hb_octahedron_genus0 homology_basis 0 "stdout:genus 0" "+${SVG}" ${OCTA} --svg ${SVG})
smt_tool_case(hb_missing_file     homology_basis 1 "does_not_exist.off: cannot open file"                                                        ${SVG} ${BAD}/does_not_exist.off --svg ${SVG})
smt_tool_case(hb_wrong_extension_txt homology_basis 1 "torus_6x4.txt: unsupported mesh format 'txt'"                                             ${SVG} ${TD}/torus_6x4.txt --svg ${SVG})
smt_tool_case(hb_duplicate_vertices homology_basis 1 "mesh has 1 boundary cycle (first at vertex 0)"                                             ${SVG} ${TD}/duplicate_vertices.off --svg ${SVG})
smt_tool_case(hb_base_vertex_out_of_range homology_basis 1 "base vertex 24 is not a vertex of the surface (the mesh has 24 vertices)"            ${SVG} ${TORUS} --base-vertex 24 --svg ${SVG})
smt_tool_case(hb_base_vertex_not_integer homology_basis 1 "option --base-vertex expects an integer, found 'x'"                                   ${SVG} ${TORUS} --base-vertex x --svg ${SVG})
smt_tool_case(hb_bad_view         homology_basis 1 "--view expects X,Y,Z, found '1,2'"                                                           ${SVG} ${TORUS} --view 1,2 --svg ${SVG})
smt_tool_case(hb_no_mesh          homology_basis 1 "expected exactly one mesh file"                                                              ""     --quiet)
smt_tool_case(hb_two_meshes       homology_basis 1 "expected exactly one mesh file"                                                              ""     ${TORUS} ${TORUS})
smt_tool_case(hb_svg_unwritable   homology_basis 1 "(does the folder exist and is it writable?)"                                                 @WORK@/blocker/out.svg ${TORUS} --svg @WORK@/blocker/out.svg)
smt_tool_case(hb_torus_ok         homology_basis 0 ""                                                                                            +${SVG} ${TORUS} --svg ${SVG} --quiet)

# --- infer_homology_map: the .vtpm corpus (written for torus_6x4 -> torus_6x4) ----------------
set(IT --source ${TORUS} --target ${TORUS})
smt_tool_case(ihm_vtpm_bad_header       infer_homology_map 1 "bad_header.vtpm:1: expected the number of source vertices, found 'twenty-four'"                     "" ${IT} --vtpm ${MAPS}/bad_header.vtpm)
smt_tool_case(ihm_vtpm_bad_unmapped     infer_homology_map 1 "bad_unmapped.vtpm:10: unmapped vertices must be written '-1 -1 0 0', found '-1 11 0 0'"             "" ${IT} --vtpm ${MAPS}/bad_unmapped.vtpm)
smt_tool_case(ihm_vtpm_empty            infer_homology_map 1 "empty.vtpm: file is empty"                                                                          "" ${IT} --vtpm ${MAPS}/empty.vtpm)
smt_tool_case(ihm_vtpm_extra_lines      infer_homology_map 1 "extra_lines.vtpm:27: unexpected content after the 24 vertex lines"                                  "" ${IT} --vtpm ${MAPS}/extra_lines.vtpm)
smt_tool_case(ihm_vtpm_header_mismatch  infer_homology_map 1 "header_mismatch.vtpm:1: header says 25 source vertices, the source mesh has 24"                     "" ${IT} --vtpm ${MAPS}/header_mismatch.vtpm)
smt_tool_case(ihm_vtpm_missing_halfedge infer_homology_map 1 "missing_halfedge.vtpm:17: halfedge (0, 13) is not in the target mesh"                               "" ${IT} --vtpm ${MAPS}/missing_halfedge.vtpm)
smt_tool_case(ihm_vtpm_nan              infer_homology_map 1 "nan.vtpm:6: barycentric weights (nan, 0.1) are not finite"                                          "" ${IT} --vtpm ${MAPS}/nan.vtpm)
smt_tool_case(ihm_vtpm_non_numeric      infer_homology_map 1 "non_numeric.vtpm:7: cannot read barycentric weight 'abc'"                                           "" ${IT} --vtpm ${MAPS}/non_numeric.vtpm)
smt_tool_case(ihm_vtpm_non_numeric_index infer_homology_map 1 "non_numeric_index.vtpm:8: cannot read vertex index 'x5'"                                           "" ${IT} --vtpm ${MAPS}/non_numeric_index.vtpm)
smt_tool_case(ihm_vtpm_target_header_mismatch infer_homology_map 1 "target_header_mismatch.vtpm:2: header says 30 target vertices, the target mesh has 24"        "" ${IT} --vtpm ${MAPS}/target_header_mismatch.vtpm)
smt_tool_case(ihm_vtpm_token_count      infer_homology_map 1 "token_count.vtpm:5: expected 'i j alpha beta', found 3 values"                                      "" ${IT} --vtpm ${MAPS}/token_count.vtpm)
smt_tool_case(ihm_vtpm_truncated        infer_homology_map 1 "truncated.vtpm: file ends after 10 of 24 vertex lines"                                              "" ${IT} --vtpm ${MAPS}/truncated.vtpm)
smt_tool_case(ihm_vtpm_vertex_out_of_range infer_homology_map 1 "vertex_out_of_range.vtpm:11: halfedge (8, 99) refers to a vertex out of range (the target mesh has 24 vertices)" "" ${IT} --vtpm ${MAPS}/vertex_out_of_range.vtpm)
smt_tool_case(ihm_vtpm_weights_out_of_range infer_homology_map 1 "weights_out_of_range.vtpm:9: barycentric weights (0.7, 0.6) out of range"                      "" ${IT} --vtpm ${MAPS}/weights_out_of_range.vtpm)
smt_tool_case(ihm_vtpm_missing_file     infer_homology_map 1 "does_not_exist.vtpm: cannot open file"                                                              "" ${IT} --vtpm ${MAPS}/does_not_exist.vtpm)
smt_tool_case(ihm_vtpm_ok               infer_homology_map 0 "stdout:\"homology_matrix\":[[1,0],[0,1]]"                                                           "" ${IT} --vtpm ${TORUS_MAP} --json)
# genus mismatch (torus against a sphere), with a well-formed vtpm and with landmarks
smt_tool_case(ihm_genus_mismatch_vtpm   infer_homology_map 1 "genus mismatch: the source surface has genus 1, the target genus 0"                                 "" --source ${TORUS} --target ${OCTA} --vtpm ${TD}/torus_on_octahedron.vtpm)
smt_tool_case(ihm_genus_mismatch_landmarks infer_homology_map 1 "genus mismatch: the source surface has genus 1, the target genus 0"                              "" --source ${TORUS} --target ${OCTA} --landmarks ${MAPS}/three.pinned ${TD}/genus0_three.pinned)
smt_tool_case(ihm_genus_mismatch_sphere infer_homology_map 1 "genus mismatch: the source surface has genus 0, the target genus 1"                                 "" --source ${SPHERE} --target ${TORUS} --landmarks ${TD}/genus0_three.pinned ${MAPS}/three.pinned)
# the .pinned / .vts corpus
smt_tool_case(ihm_landmarks_duplicate   infer_homology_map 1 "duplicate.pinned:4: duplicate landmark: vertex 2 is already listed on line 2"                       "" ${IT} --landmarks ${MAPS}/duplicate.pinned ${MAPS}/three.pinned)
smt_tool_case(ihm_landmarks_empty       infer_homology_map 1 "empty.pinned: file has no content"                                                                   "" ${IT} --landmarks ${MAPS}/empty.pinned ${MAPS}/three.pinned)
smt_tool_case(ihm_landmarks_count_mismatch infer_homology_map 1 "four.pinned lists 4 landmarks but"                                                               "" ${IT} --landmarks ${MAPS}/four.pinned ${MAPS}/three.pinned)
smt_tool_case(ihm_landmarks_negative    infer_homology_map 1 "negative.pinned:2: vertex id -2 is negative"                                                        "" ${IT} --landmarks ${MAPS}/negative.pinned ${MAPS}/three.pinned)
smt_tool_case(ihm_landmarks_non_numeric infer_homology_map 1 "non_numeric.pinned:3: cannot read vertex id 'three'"                                                "" ${IT} --landmarks ${MAPS}/non_numeric.pinned ${MAPS}/three.pinned)
smt_tool_case(ihm_landmarks_out_of_range infer_homology_map 1 "out_of_range.pinned:4: vertex id 24 out of range (the mesh has 24 vertices)"                       "" ${IT} --landmarks ${MAPS}/out_of_range.pinned ${MAPS}/three.pinned)
smt_tool_case(ihm_landmarks_out_of_range_target infer_homology_map 1 "three.pinned:2: vertex id 6 out of range (the mesh has 6 vertices)"                         "" --source ${OCTA} --target ${OCTA} --landmarks ${TD}/genus0_three.pinned ${MAPS}/three.pinned)
smt_tool_case(ihm_landmarks_too_few     infer_homology_map 1 "too_few.pinned: 2 landmarks, at least 3 are needed"                                                 "" ${IT} --landmarks ${MAPS}/too_few.pinned ${MAPS}/too_few.pinned)
smt_tool_case(ihm_landmarks_truncated_vts infer_homology_map 1 "truncated.vts:2: incomplete record"                                                               "" ${IT} --landmarks ${MAPS}/truncated.vts ${MAPS}/three.pinned)
smt_tool_case(ihm_landmarks_wrong_point_vts infer_homology_map 1 "wrong_point.vts:2: the file places vertex 1 at (5 5 5), the mesh has it at (2 0 0.7)"          "" ${IT} --landmarks ${MAPS}/wrong_point.vts ${MAPS}/wrong_point.vts)
smt_tool_case(ihm_landmarks_ok          infer_homology_map 0 ""                                                                                                   "" ${IT} --landmarks ${MAPS}/three.pinned ${MAPS}/three.pinned --quiet)
# the .mat corpus as the functional map C (eigenbases 24 x 2)
set(PHI ${TD}/torus_6x4_phi.mat ${TD}/torus_6x4_phi.mat)
smt_tool_case(ihm_mat_empty             infer_homology_map 1 "empty.mat: file is empty"                                                                           "" ${IT} --fmap ${MAPS}/empty.mat ${PHI})
smt_tool_case(ihm_mat_extra_values      infer_homology_map 1 "extra_values.mat:4: unexpected value '5'"                                                            "" ${IT} --fmap ${MAPS}/extra_values.mat ${PHI})
smt_tool_case(ihm_mat_nan               infer_homology_map 1 "nan.mat:3: matrix entry nan is not finite"                                                          "" ${IT} --fmap ${MAPS}/nan.mat ${PHI})
smt_tool_case(ihm_mat_non_numeric       infer_homology_map 1 "non_numeric.mat:3: cannot read matrix entry 'four'"                                                 "" ${IT} --fmap ${MAPS}/non_numeric.mat ${PHI})
smt_tool_case(ihm_mat_truncated         infer_homology_map 1 "truncated.mat:1: matrix is 3 x 3, expected 2 x 2"                                                   "" ${IT} --fmap ${MAPS}/truncated.mat ${PHI})
smt_tool_case(ihm_mat_wrong_size        infer_homology_map 1 "wrong_size.mat:1: matrix is 2 x 3, expected 2 x 2"                                                  "" ${IT} --fmap ${MAPS}/wrong_size.mat ${PHI})
smt_tool_case(ihm_mat_phi_wrong_rows    infer_homology_map 1 "wrong_size.mat:1: matrix is 2 x 3, expected 24 x any"                                               "" ${IT} --fmap ${TD}/identity_2x2.mat ${MAPS}/wrong_size.mat ${TD}/torus_6x4_phi.mat)
smt_tool_case(ihm_mat_ok                infer_homology_map 0 ""                                                                                                   "" ${IT} --fmap ${TD}/identity_2x2.mat ${PHI} --quiet)
# meshes and usage
smt_tool_case(ihm_source_nan            infer_homology_map 1 "nan.off: vertex 2 has a non-finite coordinate (nan 1 0)"                                            "" --source ${BAD}/nan.off --target ${TORUS} --project)
smt_tool_case(ihm_source_wrong_extension infer_homology_map 1 "points.xyz: unsupported mesh format 'xyz'"                                                          "" --source ${BAD}/points.xyz --target ${TORUS} --project)
smt_tool_case(ihm_target_missing        infer_homology_map 1 "does_not_exist.off: cannot open file"                                                               "" --source ${TORUS} --target ${BAD}/does_not_exist.off --project)
smt_tool_case(ihm_target_open           infer_homology_map 1 "boundary cycle"                                                                                      "" --source ${TORUS} --target ${BAD}/open_tetrahedron.off --project)
smt_tool_case(ihm_two_maps              infer_homology_map 1 "give exactly one map"                                                                                "" ${IT} --vtpm ${TORUS_MAP} --project)
smt_tool_case(ihm_no_map                infer_homology_map 1 "give exactly one map"                                                                                "" ${IT})
smt_tool_case(ihm_bad_objective         infer_homology_map 1 "--objective expects 'field' or 'integral', found 'bogus'"                                           "" ${IT} --project --objective bogus)
smt_tool_case(ihm_bad_time_limit        infer_homology_map 1 "option --time-limit expects a number, found 'abc'"                                                  "" ${IT} --project --time-limit abc)

# --- embed_layout -----------------------------------------------------------------------------
set(EOUT --svg ${SVG} --output @WORK@/out --quiet)
set(EGONE "${SVG}|@WORK@/out")
set(ES --target ${SPHERE} --layout ${TETRA})
smt_tool_case(el_landmark_count_mismatch embed_layout 1 "landmark count mismatch: the layout has 4 vertices but 3 landmarks were given"         ${EGONE} ${ES} --landmarks ${TD}/tetra_three.landmarks ${EOUT})
smt_tool_case(el_landmark_count_mismatch_cube embed_layout 1 "landmark count mismatch: the layout has 8 vertices but 4 landmarks were given"     ${EGONE} --target ${SPHERE} --layout ${LAYOUTS}/cube.off --landmarks ${TD}/tetra_sphere.landmarks ${EOUT})
smt_tool_case(el_landmark_duplicate  embed_layout 1 "duplicate landmark: layout vertices 1 and 3 both map to target vertex 40"                   ${EGONE} ${ES} --landmarks ${TD}/tetra_duplicate.landmarks ${EOUT})
smt_tool_case(el_landmark_out_of_range embed_layout 1 "landmark of layout vertex 3 is out of range: 162 (the target has 162 vertices)"          ${EGONE} ${ES} --landmarks ${TD}/tetra_out_of_range.landmarks ${EOUT})
smt_tool_case(el_landmark_out_of_range_torus embed_layout 1 "landmark of layout vertex 1 is out of range: 40 (the target has 24 vertices)"      ${EGONE} --target ${TORUS} --layout ${TETRA} --landmarks ${TD}/tetra_sphere.landmarks ${EOUT})
smt_tool_case(el_landmark_non_numeric embed_layout 1 "non_numeric.pinned:3: expected a vertex index"                                            ${EGONE} ${ES} --landmarks ${MAPS}/non_numeric.pinned ${EOUT})
smt_tool_case(el_landmark_missing_file embed_layout 1 "cannot open landmark file"                                                               ${EGONE} ${ES} --landmarks ${TD}/does_not_exist.landmarks ${EOUT})
smt_tool_case(el_euler_mismatch      embed_layout 1 "Euler characteristic mismatch: layout 2 (genus 0), target 0 (genus 1)"                     ${EGONE} --target ${TORUS} --layout ${TETRA} ${EOUT})
smt_tool_case(el_euler_mismatch_landmarks embed_layout 1 "Euler characteristic mismatch: layout 2 (genus 0), target 0 (genus 1)"                ${EGONE} --target ${TORUS} --layout ${TETRA} --landmarks ${MAPS}/four.pinned ${EOUT})
smt_tool_case(el_layout_too_large    embed_layout 1 "landmark matching: layout vertices 0 and 4 are both nearest to target vertex 1"            ${EGONE} --target ${TETRA} --layout ${LAYOUTS}/cube.off ${EOUT})
smt_tool_case(el_target_non_manifold embed_layout 1 "non_manifold_edge.off is not an oriented 2-manifold polygon mesh"                          ${EGONE} --target ${BAD}/non_manifold_edge.off --layout ${TETRA} ${EOUT})
smt_tool_case(el_unknown_method      embed_layout 1 "unknown method 'foo'"                                                                      ${EGONE} ${ES} --method foo ${EOUT})
smt_tool_case(el_landmarks_and_inp   embed_layout 1 "give --landmarks or --inp, not both"                                                       ${EGONE} ${ES} --landmarks ${TD}/tetra_sphere.landmarks --inp ${TD}/none.inp ${EOUT})
smt_tool_case(el_svg_unwritable      embed_layout 1 "(does the folder exist and is it writable?)"                                               @WORK@/blocker/out.svg ${ES} --landmarks ${TD}/tetra_sphere.landmarks --method greedy --svg @WORK@/blocker/out.svg --quiet)
smt_tool_case(el_output_unwritable   embed_layout 1 "cannot create directories"                                                                 "${SVG}|@WORK@/blocker/out" ${ES} --landmarks ${TD}/tetra_sphere.landmarks --method greedy --svg ${SVG} --output @WORK@/blocker/out --quiet)
smt_tool_case(el_svg_unwritable_after_output embed_layout 1 "(does the folder exist and is it writable?)"                                   "@WORK@/out/embedding.json|@WORK@/out/embedding.lem|@WORK@/out/embedding.obj|@WORK@/out/embedding_target.obj" ${ES} --landmarks ${TD}/tetra_sphere.landmarks --method greedy --output @WORK@/out --svg @WORK@/blocker/out.svg --quiet)
smt_tool_case(el_greedy_ok           embed_layout 0 ""                                                                                          "+${SVG}|+@WORK@/out/embedding.json" ${ES} --landmarks ${TD}/tetra_sphere.landmarks --method greedy ${EOUT})

# --- homology_constrained_path ----------------------------------------------------------------
smt_tool_case(hcp_class_too_long     homology_constrained_path 1 "--class has 3 coefficients, the surface needs 2g = 2"                         ${SVG} ${TORUS} --from 0 --class 1,0,0 --svg ${SVG})
smt_tool_case(hcp_class_too_short    homology_constrained_path 1 "--class has 1 coefficients, the surface needs 2g = 2"                         ${SVG} ${TORUS} --from 0 --class 1 --svg ${SVG})
smt_tool_case(hcp_class_genus0       homology_constrained_path 1 "--class has 2 coefficients, the surface needs 2g = 0"                         ${SVG} ${OCTA} --from 0 --class 1,0 --svg ${SVG})
smt_tool_case(hcp_class_not_integer  homology_constrained_path 1 "--class expects comma-separated integers, found 'x'"                            ${SVG} ${TORUS} --from 0 --class 1,x --svg ${SVG})
smt_tool_case(hcp_from_out_of_range  homology_constrained_path 1 "from vertex 24 is not a vertex of the surface (it has 24 vertices)"            ${SVG} ${TORUS} --from 24 --class 1,0 --svg ${SVG})
smt_tool_case(hcp_to_out_of_range    homology_constrained_path 1 "to vertex 99 is not a vertex of the surface (it has 24 vertices)"             ${SVG} ${TORUS} --from 0 --to 99 --class 1,0 --svg ${SVG})
smt_tool_case(hcp_base_out_of_range  homology_constrained_path 1 "base vertex 30 is not a vertex of the surface (the mesh has 24 vertices)"      ${SVG} ${TORUS} --from 0 --class 1,0 --base-vertex 30 --svg ${SVG})
smt_tool_case(hcp_missing_from       homology_constrained_path 1 "--from and --class are required"                                               ${SVG} ${TORUS} --class 1,0 --svg ${SVG})
smt_tool_case(hcp_open_mesh          homology_constrained_path 1 "mesh has 1 boundary cycle (first at vertex 0)"                                ${SVG} ${BAD}/open_tetrahedron.off --from 0 --class 1,0 --svg ${SVG})
smt_tool_case(hcp_truncated_mesh     homology_constrained_path 1 "truncated.off: file ends after 3 of 4 vertices"                               ${SVG} ${BAD}/truncated.off --from 0 --class 1,0 --svg ${SVG})
smt_tool_case(hcp_svg_unwritable     homology_constrained_path 1 "(does the folder exist and is it writable?)"                                  @WORK@/blocker/out.svg ${TORUS} --from 0 --class 1,0 --svg @WORK@/blocker/out.svg)
smt_tool_case(hcp_no_path            homology_constrained_path 2 "any:path found within 10 states"                                                     ${SVG} ${TORUS} --from 0 --class 5,5 --max-states 10 --svg ${SVG})
smt_tool_case(hcp_ok                 homology_constrained_path 0 "stdout:loop from 0 in class [1,0]: 4 edges"                                   +${SVG} ${TORUS} --from 0 --class 1,0 --svg ${SVG})

# --- dehn_twist_map ---------------------------------------------------------------------------
set(DT --source ${TORUS} --target ${TORUS} --vtpm ${TORUS_MAP})
set(DOUT --output-vtpm @WORK@/g.vtpm --svg ${SVG})
set(DGONE "@WORK@/g.vtpm|${SVG}")
smt_tool_case(dtm_loop_out_of_range  dehn_twist_map 1 "loop index 2 out of range: the target's homology basis has 2 loops (genus 1)"             ${DGONE} ${DT} --loop 2 ${DOUT})
smt_tool_case(dtm_loop_negative      dehn_twist_map 1 "loop index -1 out of range"                                                              ${DGONE} ${DT} --loop -1 ${DOUT})
smt_tool_case(dtm_separating_genus1  dehn_twist_map 1 "needs genus >= 2, the surface has genus 1"                                               ${DGONE} ${DT} --separating ${DOUT})
smt_tool_case(dtm_output_unwritable  dehn_twist_map 1 "blocker/g.vtpm: cannot create a temporary file in its folder"                            @WORK@/blocker/g.vtpm ${DT} --loop 0 --output-vtpm @WORK@/blocker/g.vtpm)
smt_tool_case(dtm_output_missing     dehn_twist_map 1 "--output-vtpm is required"                                                               "" ${DT} --loop 0)
smt_tool_case(dtm_vtpm_nan           dehn_twist_map 1 "nan.vtpm:6: barycentric weights (nan, 0.1) are not finite"                               ${DGONE} --source ${TORUS} --target ${TORUS} --vtpm ${MAPS}/nan.vtpm --loop 0 ${DOUT})
smt_tool_case(dtm_vtpm_target_mismatch dehn_twist_map 1 "torus_6x4.vtpm:2: header says 24 target vertices, the target mesh has 6"               ${DGONE} --source ${TORUS} --target ${OCTA} --vtpm ${TORUS_MAP} --loop 0 ${DOUT})
smt_tool_case(dtm_svg_unwritable_after_vtpm dehn_twist_map 1 "(does the folder exist and is it writable?)" @WORK@/g.vtpm ${DT} --loop 0 --output-vtpm @WORK@/g.vtpm --svg @WORK@/blocker/x.svg --quiet)
smt_tool_case(dtm_ok                 dehn_twist_map 0 ""                                                                                        "+@WORK@/g.vtpm|+${SVG}" ${DT} --loop 0 ${DOUT} --quiet)

# --- functional_map_homology ------------------------------------------------------------------
set(FT --source ${TORUS} --target ${TORUS} --vtpm ${TORUS_MAP})
set(FOUT --output-c @WORK@/c.mat --quiet)
smt_tool_case(fmh_k_too_large        functional_map_homology 1 "100 eigenpairs requested, need 1 <= k < 24 (the vertex count)"                  @WORK@/c.mat ${FT} --k 100 ${FOUT})
smt_tool_case(fmh_k_not_integer      functional_map_homology 1 "option --k expects an integer, found 'abc'"                                     @WORK@/c.mat ${FT} --k abc ${FOUT})
smt_tool_case(fmh_vtpm_missing_halfedge functional_map_homology 1 "missing_halfedge.vtpm:17: halfedge (0, 13) is not in the target mesh"        @WORK@/c.mat --source ${TORUS} --target ${TORUS} --vtpm ${MAPS}/missing_halfedge.vtpm --k 8 ${FOUT})
smt_tool_case(fmh_vtpm_missing_file  functional_map_homology 1 "does_not_exist.vtpm: cannot open file"                                          @WORK@/c.mat --source ${TORUS} --target ${TORUS} --vtpm ${MAPS}/does_not_exist.vtpm --k 8 ${FOUT})
smt_tool_case(fmh_source_nan         functional_map_homology 1 "nan.off: vertex 2 has a non-finite coordinate (nan 1 0)"                       @WORK@/c.mat --source ${BAD}/nan.off --target ${TORUS} --vtpm ${TORUS_MAP} --k 8 ${FOUT})
smt_tool_case(fmh_output_unwritable  functional_map_homology 1 "blocker/c.mat: cannot create a temporary file in its folder"                    @WORK@/blocker/c.mat ${FT} --k 8 --output-c @WORK@/blocker/c.mat --quiet)
smt_tool_case(fmh_ok                 functional_map_homology 0 ""                                                                               +@WORK@/c.mat ${FT} --k 8 ${FOUT})

# --- smooth_embedding -------------------------------------------------------------------------
set(SOUT --svg ${SVG} --svg-before @WORK@/before.svg --output @WORK@/out --quiet)
set(SGONE "${SVG}|@WORK@/before.svg|@WORK@/out")
set(SS --target ${SPHERE} --layout ${TETRA})
smt_tool_case(smooth_embedding_help  smooth_embedding 0 "stdout:usage: smooth_embedding"                                                      "" --help)
smt_tool_case(se_unknown_option      smooth_embedding 1 "unknown option --no-such-option"                                                     "" --no-such-option)
smt_tool_case(se_missing_target      smooth_embedding 1 "--target and --layout are required"                                                  ${SGONE} --layout ${TETRA} ${SOUT})
smt_tool_case(se_landmark_count      smooth_embedding 1 "landmark count mismatch: the layout has 4 vertices but 3 landmarks were given"       ${SGONE} ${SS} --landmarks ${TD}/tetra_three.landmarks ${SOUT})
smt_tool_case(se_landmark_duplicate  smooth_embedding 1 "duplicate landmark: layout vertices 1 and 3 both map to target vertex 40"            ${SGONE} ${SS} --landmarks ${TD}/tetra_duplicate.landmarks ${SOUT})
smt_tool_case(se_euler_mismatch      smooth_embedding 1 "Euler characteristic mismatch: layout 2 (genus 0), target 0 (genus 1)"              ${SGONE} --target ${TORUS} --layout ${TETRA} ${SOUT})
smt_tool_case(se_unknown_method      smooth_embedding 1 "unknown method 'foo'"                                                                ${SGONE} ${SS} --method foo ${SOUT})
smt_tool_case(se_bad_weights         smooth_embedding 1 "--weights expects mean-value, uniform or cotangent, found 'harmonic'"                ${SGONE} ${SS} --weights harmonic ${SOUT})
smt_tool_case(se_negative_rounds     smooth_embedding 1 "--rounds expects a non-negative integer, found -2"                                   ${SGONE} ${SS} --rounds -2 ${SOUT})
smt_tool_case(se_bad_tolerance       smooth_embedding 1 "option --tolerance expects a number, found 'abc'"                                    ${SGONE} ${SS} --tolerance abc ${SOUT})
smt_tool_case(se_negative_tolerance  smooth_embedding 1 "--tolerance expects a non-negative number, found -0.1"                               ${SGONE} ${SS} --tolerance -0.1 ${SOUT})
smt_tool_case(se_landmarks_and_inp   smooth_embedding 1 "give --landmarks or --inp, not both"                                                 ${SGONE} ${SS} --landmarks ${TD}/tetra_sphere.landmarks --inp ${TD}/none.inp ${SOUT})
smt_tool_case(se_embedding_missing   smooth_embedding 1 "cannot open"                                                                         ${SGONE} ${SS} --landmarks ${TD}/tetra_sphere.landmarks --embedding ${TD}/does_not_exist.json ${SOUT})
smt_tool_case(se_embedding_other     smooth_embedding 1 "wrong_problem.embedding.json: the embedding is for a different layout or target"    ${SGONE} ${SS} --landmarks ${TD}/tetra_sphere.landmarks --embedding ${TD}/wrong_problem.embedding.json ${SOUT})
smt_tool_case(se_svg_unwritable      smooth_embedding 1 "(does the folder exist and is it writable?)"                                         "@WORK@/out/smoothed.lem|@WORK@/out/smoothed.obj|@WORK@/out/smoothed_polylines.txt|@WORK@/before.svg" ${SS} --landmarks ${TD}/tetra_sphere.landmarks --output @WORK@/out --svg-before @WORK@/before.svg --svg @WORK@/blocker/out.svg --quiet)
smt_tool_case(se_output_unwritable   smooth_embedding 1 "cannot create directories"                                                           "${SVG}|@WORK@/blocker/out" ${SS} --landmarks ${TD}/tetra_sphere.landmarks --svg ${SVG} --output @WORK@/blocker/out --quiet)
smt_tool_case(se_ok                  smooth_embedding 0 "stdout:\"valid\":true"                                                                "+${SVG}|+@WORK@/before.svg|+@WORK@/out/smoothed.lem|+@WORK@/out/smoothed_polylines.txt" ${SS} --landmarks ${TD}/tetra_sphere.landmarks --json ${SOUT})

if(_smt_tools_skipped GREATER 0)
  message(STATUS "Tool tests: ${_smt_tools_skipped} cases skipped (SMT_CGAL_MESH_DIR unknown)")
endif()
