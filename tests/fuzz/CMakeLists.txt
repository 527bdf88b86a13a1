# libFuzzer targets for the parsers that take bytes from outside (docs/fuzzing.md). Configured
# only with -DVLPG_FUZZ=ON (the 'fuzz' presets), by clang, into a build tree of its own: the
# parsers' translation units are compiled here with the fuzzer's coverage instrumentation,
# AddressSanitizer and UBSan; the rest of the project is not built.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VLPG_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14; "
                      "got ${CMAKE_CXX_COMPILER_ID}")
endif()

set(VLPG_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The read-only ../shared folder")
set(VLPG_FUZZ_SECONDS 25 CACHE STRING "Seconds each fuzz target runs under ctest")
set(VLPG_FUZZ_INPUT_TIMEOUT 10 CACHE STRING "Seconds one input may take before it is a finding")
set(VLPG_FUZZ_BPE "${VLPG_SHARED_DIR}/clip/bpe_simple_vocab_16e6.txt.gz" CACHE FILEPATH
    "CLIP's BPE merges list, for the tokenizer target")
if(NOT EXISTS "${VLPG_FUZZ_BPE}")
  message(FATAL_ERROR "VLPG_FUZZ_BPE=${VLPG_FUZZ_BPE} does not exist (the tokenizer target needs "
                      "CLIP's merges list from ../shared/clip)")
endif()

# -O1 -g as libFuzzer recommends; no recovery, so any UBSan report is a crash libFuzzer saves.
set(VLPG_FUZZ_COMPILE_OPTIONS -O1 -g -fno-omit-frame-pointer
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
set(VLPG_FUZZ_LINK_OPTIONS -fsanitize=fuzzer,address,undefined)

# The project's translation units the targets need, and nothing more. One static library: each
# target's link pulls only the objects it references.
set(VLPG_FUZZ_PROJECT_SOURCES
  core/geometry/angle.cc
  core/geometry/pose2.cc
  core/map/map_io.cc
  core/map/map_limits.cc
  core/map/occupancy_grid.cc
  core/nav/mission_types.cc
  core/options/option_checks.cc
  core/perception/clip/clip_preprocess.cc
  core/perception/clip/clip_text_normalizer.cc
  core/perception/clip/clip_tokenizer.cc
  core/perception/clip/html_unescape.cc
  core/perception/clip/mapped_file.cc
  core/perception/clip/pil_bicubic_resize.cc
  core/perception/clip/safetensors.cc
  core/perception/clip/unicode_class.cc
  core/perception/clip/unicode_tables.cc
  core/perception/clip/utf8.cc
  core/perception/image_decode.cc
  server/api/map_json.cc
  server/api/mission_json.cc
  server/api/pose_json.cc
  server/foxglove/foxglove_protocol.cc
  server/http/api_error.cc
  server/http/base64.cc
  server/http/http_types.cc
  server/http/json_body.cc
  server/http/router.cc
  server/http/origin_policy.cc
  server/http/static_files.cc
  server/json/strict_object.cc
  server/robot/robot_protocol.cc
  server/world/world_json.cc
  server/world/world_spec_json.cc)
list(TRANSFORM VLPG_FUZZ_PROJECT_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
add_library(vlpg_fuzz_parsers STATIC ${VLPG_FUZZ_PROJECT_SOURCES})
target_include_directories(vlpg_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(vlpg_fuzz_parsers PRIVATE ${VLPG_FUZZ_COMPILE_OPTIONS})
find_package(ZLIB REQUIRED)
target_link_libraries(vlpg_fuzz_parsers
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json
  PRIVATE vlpg_warnings ZLIB::ZLIB)
add_library(vlpg_fuzz_util STATIC fuzz_util.cc)
target_compile_options(vlpg_fuzz_util PRIVATE ${VLPG_FUZZ_COMPILE_OPTIONS})
target_link_libraries(vlpg_fuzz_util PUBLIC vlpg_fuzz_parsers PRIVATE vlpg_warnings)

# One libFuzzer executable and one ctest test per tests/fuzz/<target>_fuzzer.cc. The test runs
# the target for VLPG_FUZZ_SECONDS on a fresh copy of its seed corpus (tests/fuzz/corpus/<target>)
# and fails on any finding; fuzz_summary then prints one line per target and a closing total.
set(VLPG_FUZZ_TARGETS
  base64 clip_tokenizer foxglove_protocol jpeg_decode json_body map_json map_server robot_protocol
  router safetensors world_objects world_spec)
set(VLPG_FUZZ_WORK_DIR ${CMAKE_CURRENT_BINARY_DIR}/work)
foreach(target IN LISTS VLPG_FUZZ_TARGETS)
  add_executable(${target}_fuzzer ${target}_fuzzer.cc)
  target_compile_options(${target}_fuzzer PRIVATE ${VLPG_FUZZ_COMPILE_OPTIONS})
  target_link_options(${target}_fuzzer PRIVATE ${VLPG_FUZZ_LINK_OPTIONS})
  target_link_libraries(${target}_fuzzer PRIVATE vlpg_fuzz_util vlpg_warnings)
  target_compile_definitions(${target}_fuzzer PRIVATE VLPG_FUZZ_BPE="${VLPG_FUZZ_BPE}")
  add_test(NAME fuzz_${target}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${target}_fuzzer>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${VLPG_FUZZ_WORK_DIR}/${target}
                   ${VLPG_FUZZ_SECONDS} ${VLPG_FUZZ_INPUT_TIMEOUT})
  math(EXPR test_timeout "${VLPG_FUZZ_SECONDS} + 120")
  set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT ${test_timeout}
                       FIXTURES_REQUIRED fuzz_runs)
endforeach()

list(LENGTH VLPG_FUZZ_TARGETS target_count)
add_test(NAME fuzz_summary
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_summary.sh ${VLPG_FUZZ_WORK_DIR} ${target_count})
set_tests_properties(fuzz_summary PROPERTIES LABELS fuzz FIXTURES_CLEANUP fuzz_runs)
