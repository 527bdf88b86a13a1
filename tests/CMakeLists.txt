# One GoogleTest executable per *_test.cc file, named after its mirrored path.
set(VLPG_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The read-only ../shared folder")
if(NOT EXISTS "${VLPG_SHARED_DIR}/worlds/aws_small_house/map.yaml")
  message(FATAL_ERROR "VLPG_SHARED_DIR=${VLPG_SHARED_DIR} has no worlds/aws_small_house; "
                      "clone the repository next to ../shared or pass -DVLPG_SHARED_DIR=...")
endif()

file(GLOB_RECURSE VLPG_TEST_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/db/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/server/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/api/*_test.cc)
# The black-box clients of the API tests, compiled once (Beast's templates are slow to build).
add_library(vlpg_api_test_client STATIC api/api_client.cc)
target_include_directories(vlpg_api_test_client PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vlpg_api_test_client PUBLIC nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE vlpg_warnings)
foreach(src IN LISTS VLPG_TEST_SOURCES)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  string(REGEX REPLACE "\\.cc$" "" name ${rel})
  string(REPLACE "/" "_" name ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE vlpg_server vlpg_db vlpg_core vlpg_api_test_client
                        GTest::gtest_main GTest::gmock vlpg_warnings)
  target_compile_definitions(${name} PRIVATE
    VLPG_SHARED_DIR="${VLPG_SHARED_DIR}"
    VLPG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VLPG_CLI_PATH="$<TARGET_FILE:vlpg-nav>"
    VLPG_TEST_HELPER_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(${name} vlpg-nav)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endforeach()

if(VLPG_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Formatting is part of the suite: every C++ file of ours must be clang-format clean.
find_program(VLPG_CLANG_FORMAT clang-format)
if(VLPG_CLANG_FORMAT)
  file(GLOB_RECURSE VLPG_FORMATTED_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/core/*.h ${PROJECT_SOURCE_DIR}/core/*.cc
       ${PROJECT_SOURCE_DIR}/db/*.h ${PROJECT_SOURCE_DIR}/db/*.cc
       ${PROJECT_SOURCE_DIR}/server/*.h ${PROJECT_SOURCE_DIR}/server/*.cc
       ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/tests/*.cc)
  add_test(NAME clang_format COMMAND ${VLPG_CLANG_FORMAT} --dry-run --Werror ${VLPG_FORMATTED_SOURCES})
  set_tests_properties(clang_format PROPERTIES LABELS lint)
endif()

# The Docker files cannot be built here (no engine), but the compose file must parse and both
# Docker stages must install their packages with the script CI uses.
find_program(VLPG_DOCKER_COMPOSE docker-compose)
if(VLPG_DOCKER_COMPOSE)
  add_test(NAME docker_compose_config
           COMMAND ${CMAKE_COMMAND} -E env VLPG_TOKEN=lint
                   ${VLPG_DOCKER_COMPOSE} -f ${PROJECT_SOURCE_DIR}/docker/compose.yaml config -q)
  set_tests_properties(docker_compose_config PROPERTIES LABELS lint)
  # Without a token compose stops at once with the message (not a service in a restart loop).
  add_test(NAME docker_compose_needs_a_token
           COMMAND bash -c "env -u VLPG_TOKEN ${VLPG_DOCKER_COMPOSE} -f docker/compose.yaml config -q 2>&1 | grep -q 'set VLPG_TOKEN'"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(docker_compose_needs_a_token PROPERTIES LABELS lint)
endif()
# `.ci/run` runs exactly the README's test command: its last line must stand as a line there.
add_test(NAME ci_runs_the_readme_test_command
         COMMAND bash -c "grep -qxF -- \"$(tail -n 1 .ci/run)\" README.md"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(ci_runs_the_readme_test_command PROPERTIES LABELS lint)
add_test(NAME dockerfile_uses_install_deps
         COMMAND grep -c "install-deps.sh" ${PROJECT_SOURCE_DIR}/docker/Dockerfile)
set_tests_properties(dockerfile_uses_install_deps PROPERTIES LABELS lint
                     PASS_REGULAR_EXPRESSION "^[4-9]")

# Browser tests of the dashboard (tests/e2e): Debian's chromium driven by playwright-core from
# npm, against the real `vlpg-nav serve`. The fixture installs playwright-core from the lockfile
# into the build tree (never a browser: playwright-core downloads none); RUN_SERIAL because the
# simulated robot runs in real time and must not starve next to the other suites on 2 cores.
find_program(VLPG_NODE node)
find_program(VLPG_NPM npm)
find_program(VLPG_CHROMIUM NAMES chromium chromium-browser)

# A test fixture '<name>_npm_ci' (FIXTURES_SETUP <name>_deps) that installs the npm packages of
# tests/<folder> from its lockfile into build/tests/<folder> (--ignore-scripts: nothing runs).
function(vlpg_npm_fixture name folder)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${folder})
  configure_file(${folder}/package.json ${dir}/package.json COPYONLY)
  configure_file(${folder}/package-lock.json ${dir}/package-lock.json COPYONLY)
  add_test(NAME ${name}_npm_ci
           COMMAND ${VLPG_NPM} ci --no-audit --no-fund --ignore-scripts
           WORKING_DIRECTORY ${dir})
  set_tests_properties(${name}_npm_ci PROPERTIES LABELS e2e TIMEOUT 300
                       FIXTURES_SETUP ${name}_deps
                       ENVIRONMENT "PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1")
endfunction()

# A Node test '<name>' running tests/<script> against the real vlpg-nav, serial (its robot runs
# in real time), with the packages of fixture <name>_deps found through the variable
# 'modules_var' = 'modules_dir'.
function(vlpg_node_e2e name script modules_var modules_dir)
  add_test(NAME ${name} COMMAND ${VLPG_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                                $<TARGET_FILE:vlpg-nav>)
  set_tests_properties(${name} PROPERTIES LABELS e2e TIMEOUT 900 RUN_SERIAL TRUE
                       FIXTURES_REQUIRED ${name}_deps
                       ENVIRONMENT "VLPG_SOURCE_DIR=${PROJECT_SOURCE_DIR};${modules_var}=${modules_dir}")
endfunction()

if(VLPG_NODE AND VLPG_NPM AND VLPG_CHROMIUM)
  set(VLPG_E2E_DIR ${CMAKE_CURRENT_BINARY_DIR}/e2e)
  vlpg_npm_fixture(dashboard_e2e e2e)
  # dashboard_e2e: the dashboard itself. cross_origin_e2e: a page from another origin (and a
  # rebinding name) must not drive the service or open its WebSockets, while the dashboard on
  # its own origin still works. Same harness and packages.
  foreach(e2e IN ITEMS dashboard_e2e cross_origin_e2e)
    add_test(NAME ${e2e} COMMAND ${VLPG_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${e2e}.mjs
                                 $<TARGET_FILE:vlpg-nav>)
    set_tests_properties(${e2e} PROPERTIES LABELS e2e TIMEOUT 600 RUN_SERIAL TRUE
                         FIXTURES_REQUIRED dashboard_e2e_deps
                         ENVIRONMENT "VLPG_SOURCE_DIR=${PROJECT_SOURCE_DIR};VLPG_CHROMIUM=${VLPG_CHROMIUM};VLPG_E2E_NODE_MODULES=${VLPG_E2E_DIR}/node_modules;VLPG_E2E_ARTIFACTS=${VLPG_E2E_DIR}/artifacts;PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1")
  endforeach()
else()
  message(STATUS "dashboard_e2e skipped: needs node, npm and chromium (docker/install-deps.sh)")
endif()

# The Foxglove WebSocket endpoint (tests/foxglove) with Foxglove's own client and schemas from
# npm (@foxglove/ws-protocol, @foxglove/schemas, ajv, ws; exact versions in the lockfile),
# against the real `vlpg-nav serve` at the default simulation rate; RUN_SERIAL as the dashboard
# test (the robot runs in real time). It prints the bytes/s of every channel.
if(VLPG_NODE AND VLPG_NPM)
  set(VLPG_FOXGLOVE_DIR ${CMAKE_CURRENT_BINARY_DIR}/foxglove)
  vlpg_npm_fixture(foxglove_e2e foxglove)
  vlpg_node_e2e(foxglove_e2e foxglove/foxglove_test.mjs VLPG_FOXGLOVE_NODE_MODULES
                ${VLPG_FOXGLOVE_DIR}/node_modules)
else()
  message(STATUS "foxglove_e2e skipped: needs node and npm (docker/install-deps.sh)")
endif()

# `serve --robot ros2` (tests/e2e/ros2) against Foxglove's own FoxgloveServer playing a ROS 2
# robot through foxglove_bridge's protocol, the simulator (`vlpg-nav sim-robot`) behind it and
# every message in ROS 2 CDR by @foxglove/rosmsg2-serialization (exact versions in the
# lockfile). RUN_SERIAL: the robot runs in (2x) real time. It prints the odometry -> cmd_vel
# latency and the bandwidth of every topic.
if(VLPG_NODE AND VLPG_NPM)
  set(VLPG_ROS2_E2E_DIR ${CMAKE_CURRENT_BINARY_DIR}/e2e/ros2)
  vlpg_npm_fixture(ros2_e2e e2e/ros2)
  vlpg_node_e2e(ros2_e2e e2e/ros2/ros2_e2e.mjs VLPG_ROS2_NODE_MODULES
                ${VLPG_ROS2_E2E_DIR}/node_modules)
else()
  message(STATUS "ros2_e2e skipped: needs node and npm (docker/install-deps.sh)")
endif()
