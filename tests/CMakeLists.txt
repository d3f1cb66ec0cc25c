include(GoogleTest)

# Helpers shared by the tests: the path of ../shared and skip messages.
add_library(gcasp_test_support STATIC support/test_data.cc)
target_include_directories(gcasp_test_support PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(gcasp_test_support PUBLIC gcasp::core GTest::gtest)

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(eval)
add_subdirectory(io)
add_subdirectory(qa)
