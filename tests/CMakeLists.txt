find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(orocos_kdl REQUIRED)
include(GoogleTest)

# One test executable; one source file per module (tests/<module>_test.cpp).
file(GLOB TVPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# tools/cell_series.cpp: the generator of the new-arm random series, tested in check_test.cpp.
add_executable(tvplan_tests ${TVPLAN_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/tools/cell_series.cpp)
target_include_directories(tvplan_tests PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/tools)
# render_test.cpp draws pictures: the test executable links the render library on top of the core.
target_link_libraries(tvplan_tests PRIVATE tvplan_core tvplan_render PkgConfig::OSMESA GTest::gtest GTest::gtest_main
  rapidcheck rapidcheck_gtest ${orocos_kdl_LIBRARIES})
target_compile_definitions(tvplan_tests PRIVATE
  TVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TVPLAN_BINARY="$<TARGET_FILE:tvplan>"
  TVPLAN_JOINT_TRAJECTORY="$<TARGET_FILE:joint_trajectory>")
add_dependencies(tvplan_tests tvplan joint_trajectory)
# urdf_test.cpp: KDL's own URDF parser as the oracle (libkdl-parser-dev; its header needs urdfdom's).
find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
pkg_check_modules(URDFDOM_TESTS REQUIRED IMPORTED_TARGET urdfdom)
target_link_libraries(tvplan_tests PRIVATE ${KDL_PARSER_LIBRARY} PkgConfig::URDFDOM_TESTS)
gtest_discover_tests(tvplan_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

# Every scene under scenes/ must validate against the schema.
find_program(XMLLINT xmllint REQUIRED)
add_test(NAME schema.scenes_validate
  COMMAND ${CMAKE_COMMAND} -DXMLLINT=${XMLLINT} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_scenes.cmake)
