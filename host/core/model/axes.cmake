# adit_axes: the axis frames and file axis mappings of host/core/model/axes.cpp
# as a small static library, so the importer plugins parse an `axes` text
# exactly as `adit mesh --file-axes` does without linking all of adit_core
# (which also compiles this file). Included by each plugin that needs it.
include_guard(GLOBAL)
add_library(adit_axes STATIC ${CMAKE_CURRENT_LIST_DIR}/axes.cpp)
target_include_directories(adit_axes PUBLIC ${CMAKE_CURRENT_LIST_DIR}/../..)
target_link_libraries(adit_axes PUBLIC Adit::sdk PRIVATE adit_warnings)
# Hidden: a plugin keeps its copy to itself rather than exporting adit::core names.
set_target_properties(adit_axes PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
