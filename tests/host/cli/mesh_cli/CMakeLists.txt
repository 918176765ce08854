# `adit mesh --file-axes` end to end: the real program meshes an example in
# another axis convention, and the surface reader (with the same mapping)
# reads it back. Runs the program through tests/support's run_adit.
adit_add_test(test_cli_mesh
  SOURCES mesh_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/run_adit.cpp
  LIBRARIES adit_surface_formats)
add_dependencies(test_cli_mesh adit extrusion_mesher skin_mesher quadtree_facer surface_io)
