find_package(Catch2 2 REQUIRED)
include(Catch)
add_executable(rmdf_tests tests_main.cpp test_construction.cpp test_input.cpp test_cli.cpp test_certify.cpp)
target_link_libraries(rmdf_tests PRIVATE rmdf::proofs Catch2::Catch2)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
target_compile_definitions(rmdf_tests PRIVATE
  RMDF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RMDF_BINARY="$<TARGET_FILE:rmdf>"
  RMDF_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(rmdf_tests rmdf)
catch_discover_tests(rmdf_tests)
