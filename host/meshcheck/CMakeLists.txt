# adit_meshcheck: validity checks of excavation surfaces (closed, oriented,
# free of intersections, well shaped). CGAL is confined to intersections.cpp.
find_package(CGAL REQUIRED)
find_package(TetGen)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

add_library(adit_meshcheck STATIC
  mesh_check.cpp
  edge_topology.cpp
  open_boundaries.cpp
  triangle_quality.cpp
  duplicate_nodes.cpp
  intersections.cpp
  orientation_repair.cpp
  tetgen_opinion.cpp
  report_json.cpp
  defect_list.cpp
  solve_gate.cpp)
target_include_directories(adit_meshcheck PUBLIC ${PROJECT_SOURCE_DIR}/host)
target_link_libraries(adit_meshcheck
  PUBLIC Adit::sdk nlohmann_json::nlohmann_json
  PRIVATE CGAL::CGAL Threads::Threads adit_warnings)
if(TETGEN_EXECUTABLE)
  target_compile_definitions(adit_meshcheck PRIVATE ADIT_TETGEN_EXECUTABLE="${TETGEN_EXECUTABLE}")
endif()
