# vlpg_server: adapters (JSON, config) and the vlpg-nav executable.
file(GLOB_RECURSE VLPG_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM VLPG_SERVER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(vlpg_server STATIC ${VLPG_SERVER_SOURCES})
target_include_directories(vlpg_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vlpg_server PUBLIC vlpg_core vlpg_db nlohmann_json::nlohmann_json
  Threads::Threads PRIVATE vlpg_warnings)

add_executable(vlpg-nav main.cc)
target_link_libraries(vlpg-nav PRIVATE vlpg_server vlpg_warnings)
