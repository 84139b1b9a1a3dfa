# libFuzzer harnesses for the scene and CSV readers (issue 20), a project of its own so that the
# normal (gcc) build is untouched. Needs clang with libFuzzer; tools/fuzz configures, builds and
# runs it:  cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.20)
project(tvplan_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(assimp 5.2 REQUIRED)
find_package(muparser REQUIRED)
# URDF robots (src/io/urdf_reader.cpp): urdfdom, which logs through console_bridge.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

# -O1 (after the build type's -O2, so it wins): clang 14 crashes compiling scene_reader.cpp at
# -O2 with these sanitizers.
set(FUZZ_FLAGS -O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# The readers and what they build: io/ and model/ (topology, tessellation, mass properties, motions),
# and termination/ (the CSV reader asks a stop condition).
file(GLOB READER_SOURCES CONFIGURE_DEPENDS ${ROOT}/src/io/*.cpp ${ROOT}/src/model/*.cpp ${ROOT}/src/termination/*.cpp)
add_library(tvplan_readers STATIC ${READER_SOURCES})
target_include_directories(tvplan_readers PUBLIC ${ROOT}/src)
target_compile_options(tvplan_readers PUBLIC ${FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_libraries(tvplan_readers PUBLIC Eigen3::Eigen tinyxml2::tinyxml2 assimp::assimp muparser::muparser PkgConfig::URDFDOM)

foreach(harness scene_reader_fuzz csv_reader_fuzz)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE tvplan_readers)
  target_link_options(${harness} PRIVATE ${FUZZ_FLAGS} -fsanitize=fuzzer)
endforeach()
