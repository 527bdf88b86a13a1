# vlpg_server: adapters (JSON, config) and the vlpg-nav executable.
file(GLOB_RECURSE VLPG_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(REMOVE_ITEM VLPG_SERVER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
add_library(vlpg_server STATIC ${VLPG_SERVER_SOURCES})
target_include_directories(vlpg_server PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vlpg_server PUBLIC vlpg_core vlpg_db nlohmann_json::nlohmann_json
  Threads::Threads PRIVATE vlpg_warnings)

add_executable(vlpg-nav main.cc)
target_link_libraries(vlpg-nav PRIVATE vlpg_server vlpg_warnings)

# The shipped sim_clip model is found beside an installed executable
# (<prefix>/share/vlpg-nav/models/sim_clip) or, in a build tree, in the sources.
target_compile_definitions(vlpg_server PRIVATE VLPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS vlpg-nav RUNTIME DESTINATION bin)
install(DIRECTORY models/sim_clip DESTINATION share/vlpg-nav/models
        FILES_MATCHING PATTERN "*.safetensors" PATTERN "*.txt.gz" PATTERN "*.md" PATTERN "LICENSE")
