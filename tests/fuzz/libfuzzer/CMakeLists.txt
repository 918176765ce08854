# The libFuzzer build of the importer fuzz targets (configured by
# ../run_fuzz.sh with clang++). Compiles the reader sources directly, with
# the fuzzer and AddressSanitizer; dxflib is Debian's (not instrumented).
cmake_minimum_required(VERSION 3.21)
project(AditFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(root ${CMAKE_CURRENT_SOURCE_DIR}/../../..)
list(APPEND CMAKE_MODULE_PATH ${root}/third_party/cmake)
find_package(Dxflib REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)  # fit-point splines solve with Eigen's sparse LU

set(sanitize -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
file(GLOB surface_sources ${root}/plugins/surface_io/*.cpp)
list(FILTER surface_sources EXCLUDE REGEX "surface_importer\\.cpp$")
# Axis mappings, vertex welding and file reading are the SDK support
# library's (Adit::viz).
file(GLOB viz_sources ${root}/sdk/viz/src/*.cpp)
list(APPEND surface_sources ${viz_sources})
file(GLOB dxf_sources ${root}/plugins/dxf_import/*.cpp)
list(FILTER dxf_sources EXCLUDE REGEX "dxf_importer\\.cpp$")

add_executable(fuzz_surface ../fuzz_surface.cpp ${surface_sources})
add_executable(fuzz_dxf ../fuzz_dxf.cpp ${surface_sources} ${dxf_sources})
foreach(t fuzz_surface fuzz_dxf)
  target_include_directories(${t} PRIVATE ${root}/sdk/include ${root}/sdk/viz/include ${root}/plugins/surface_io
                             ${root}/plugins/dxf_import)
  target_compile_options(${t} PRIVATE ${sanitize})
  target_link_options(${t} PRIVATE ${sanitize})
endforeach()
target_link_libraries(fuzz_dxf PRIVATE Dxflib::Dxflib Eigen3::Eigen)
