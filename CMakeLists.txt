cmake_minimum_required(VERSION 3.20)
project(tvplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(TVPLAN_WERROR "Treat warnings as errors" OFF)
option(TVPLAN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TVPLAN_BENCH "Build benchmarks under tools/" ON)

# -Wswitch-enum: a switch over an enum names every enumerator (no `default:` hiding one), so a new
# kind of joint, shape or trajectory is a compile error wherever it matters.
add_compile_options(-Wall -Wextra -Wswitch-enum)
if(TVPLAN_WERROR)
  add_compile_options(-Werror)
endif()
if(TVPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12 reports false "may be used uninitialized" inside libstdc++'s <regex> and
  # std::function when ASan instruments them (GCC bug 105616 and relatives): keep the
  # warning visible but do not fail the sanitizer build on it.
  add_compile_options(-Wno-error=maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)
find_package(assimp 5.2 REQUIRED)
find_package(fcl 0.7 REQUIRED)
find_package(muparser REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# URDF robots (src/io/urdf_reader.cpp): urdfdom, which logs through console_bridge.
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

# The core library: model, io, kinematics, dynamics, collision, trajectory, rating, planner and
# verify, with no graphics dependency. Components are folders; each has a small public header
# named after the folder.
file(GLOB_RECURSE TVPLAN_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER TVPLAN_CORE_SOURCES EXCLUDE REGEX "/src/(cli|render)/")
add_library(tvplan_core STATIC ${TVPLAN_CORE_SOURCES})
target_include_directories(tvplan_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(tvplan_core PUBLIC TVPLAN_VERSION="${PROJECT_VERSION}")
target_link_libraries(tvplan_core PUBLIC Eigen3::Eigen fcl tinyxml2::tinyxml2 assimp::assimp
  muparser::muparser nlohmann_json::nlohmann_json)
target_link_libraries(tvplan_core PRIVATE PkgConfig::URDFDOM)

# Pictures (src/render/): scene strips, plots and c-space slices, on top of the core, drawn
# with OSMesa (off-screen OpenGL) and cairo.
file(GLOB TVPLAN_RENDER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/render/*.cpp)
add_library(tvplan_render STATIC ${TVPLAN_RENDER_SOURCES})
# OSMesa's headers only: whoever links tvplan_render also links libOSMesa (the tests) or
# src/cli/osmesa_loader.cpp, which loads it on the first picture (the tvplan executable).
target_link_libraries(tvplan_render PUBLIC tvplan_core PkgConfig::CAIRO)
target_include_directories(tvplan_render PRIVATE $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>)

file(GLOB TVPLAN_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(tvplan ${TVPLAN_CLI_SOURCES})
target_include_directories(tvplan PRIVATE $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(tvplan PRIVATE tvplan_core tvplan_render CLI11::CLI11 ${CMAKE_DL_LIBS})
# src/cli/assimp_loader.cpp and cairo_loader.cpp define the assimp and cairo entry points tvplan
# calls and load each library on its first use (a mesh file, a picture): with --as-needed the
# executable does not load them at start-up.
target_link_options(tvplan PRIVATE LINKER:--as-needed)

# tools/joint_trajectory: a trajectory CSV as ROS's trajectory_msgs/JointTrajectory in JSON.
add_executable(joint_trajectory ${PROJECT_SOURCE_DIR}/tools/joint_trajectory.cpp)
target_link_libraries(joint_trajectory PRIVATE tvplan_core CLI11::CLI11)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(TVPLAN_BENCH)
  add_subdirectory(tools)
endif()
