add_library(adit_ribbons_algo STATIC tensor_sampler.cpp trajectory.cpp)
target_include_directories(adit_ribbons_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(adit_ribbons_algo PUBLIC Adit::viz PRIVATE adit_warnings)
adit_add_plugin(trajectory_ribbons SOURCES ribbon_visualizer.cpp LIBRARIES adit_ribbons_algo)
