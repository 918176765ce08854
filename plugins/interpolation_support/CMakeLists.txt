# Pieces the interpolator plugins share (not a plugin): the k-d tree
# neighbour search (nanoflann), the dense RBF fit (Eigen), the checks on scattered data (sizes, finite
# numbers, duplicate points) and the data's typical spacing. Static and
# position-independent, linked into each interpolator plugin.
find_package(nanoflann REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
add_library(adit_interpolation_support STATIC neighbour_search.cpp rbf_model.cpp scattered_data.cpp)
target_include_directories(adit_interpolation_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(adit_interpolation_support PUBLIC Adit::sdk PRIVATE nanoflann::nanoflann Eigen3::Eigen)
target_compile_features(adit_interpolation_support PUBLIC cxx_std_17)
target_compile_options(adit_interpolation_support PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
set_target_properties(adit_interpolation_support PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
if(TARGET adit_warnings)
  target_link_libraries(adit_interpolation_support PRIVATE adit_warnings)
endif()
