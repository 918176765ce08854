# Modelling in the desktop program, without a window: polyline edits and
# their undo, the work plane, parts from recipes and the recipe follower
# (with the real mesher plugins, loaded from the build's plugin folder).
adit_add_test(test_modelling
  SOURCES polyline_edits_test.cpp polyline_commands_test.cpp work_plane_test.cpp recipe_follower_test.cpp
          vertex_snap_test.cpp
  LIBRARIES adit_core adit_mesh_invariants)
add_dependencies(test_modelling extrusion_mesher skin_mesher quadtree_facer)
