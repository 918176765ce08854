# adit_viz_scalars: the derived-scalar, sampling and contouring code of
# host/core/scalars as a small static library, so visualizer plugins can use
# it without linking all of adit_core (which also compiles these files).
# Included by each plugin that needs it; defines the target once.
include_guard(GLOBAL)
file(GLOB adit_viz_scalar_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*.cpp)
list(SORT adit_viz_scalar_sources)
add_library(adit_viz_scalars STATIC ${adit_viz_scalar_sources})
target_include_directories(adit_viz_scalars PUBLIC ${CMAKE_CURRENT_LIST_DIR}/../..)
target_link_libraries(adit_viz_scalars PUBLIC Adit::sdk PRIVATE adit_warnings)
set_target_properties(adit_viz_scalars PROPERTIES POSITION_INDEPENDENT_CODE ON)
