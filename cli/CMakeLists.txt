find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
file(GLOB FLEXHEX_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(flexhex_cli ${FLEXHEX_CLI_SOURCES})
set_target_properties(flexhex_cli PROPERTIES OUTPUT_NAME flexhex)
target_link_libraries(flexhex_cli PRIVATE flexhex::flexhex flexhex_warnings CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json)
install(TARGETS flexhex_cli)
