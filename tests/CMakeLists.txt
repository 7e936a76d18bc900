find_package(GTest REQUIRED)
include(GoogleTest)

# Where the Khronos glTF samples live (beside the checkout); tests skip when absent.
set(GBR_GLTF_SAMPLES "${CMAKE_SOURCE_DIR}/../shared/gltf-samples" CACHE PATH "glTF sample models")
find_program(GLSLANG_VALIDATOR glslangValidator)

# What every test file is compiled with (and the precompiled header with it, so that GCC
# accepts the header in each of them: the same options, definitions and language level).
function(gbr_test_compile_settings target)
  target_link_libraries(${target} PRIVATE gbr_compile_flags glm::glm GTest::gtest)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    GBR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" GBR_GLTF_SAMPLES="${GBR_GLTF_SAMPLES}"
    GBR_GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}" GBR_BINARY="$<TARGET_FILE:gbr>")
  if(GBR_SANITIZE)
    # The sanitized CI build optimises gbr's libraries (-O1), where the tests spend their
    # time, but not the test files themselves: they compile 40 % faster at -O0 and run the
    # same checks (docs/hardening.md).
    target_compile_options(${target} PRIVATE -O0)
  endif()
endfunction()

if(GBR_TEST_PCH)
  # The ~60 test files parse gtest, glm and the standard headers in about 4 s of CPU each
  # under the sanitized -O0 build; one precompiled header, reused by every test executable,
  # parses them once (docs/hardening.md has the measurement). -Winvalid-pch turns a header
  # GCC would silently skip (options that drifted apart) into an error of the -Werror build.
  add_library(gbr_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/test_pch.cpp)
  gbr_test_compile_settings(gbr_test_pch)
  target_precompile_headers(gbr_test_pch PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support/test_pch.h)
endif()

# One executable per test file, so a file's tests build and fail on their own.
function(gbr_test_executable file libs)
  get_filename_component(name ${file} NAME_WE)
  add_executable(${name} ${file})
  target_link_libraries(${name} PRIVATE ${libs} GTest::gtest_main)
  gbr_test_compile_settings(${name})
  if(GBR_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM gbr_test_pch)
    target_compile_options(${name} PRIVATE -Winvalid-pch)
  endif()
  set(GBR_LAST_TEST ${name} PARENT_SCOPE)
endfunction()

# Tier 1: plain-data tests (scene, image, metrics, reference), no GL context needed.
file(GLOB GBR_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
foreach(file ${GBR_UNIT_TESTS})
  gbr_test_executable(${file} "gbr_reference;gbr_frame;gbr_scene;gbr_image")
  gtest_discover_tests(${GBR_LAST_TEST} TEST_PREFIX "unit." DISCOVERY_TIMEOUT 60)
endforeach()
# The fuzz findings replay through the fuzz targets' own entry points and property checks.
target_sources(test_fuzz_regressions PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_inputs.cpp)

# Tier 2: GL tests, run once per headless backend (GBR_TEST_BACKEND selects it). Both
# backends drive the same Mesa llvmpipe through different context front ends, so only the
# tests of what a front end can change run on OSMesa in CI (GBR_BACKEND_SMOKE_TESTS: context
# and limits, GL object lifetimes, readback of every target format, end-to-end pixels, the
# shading functions); the OSMesa copies of the others carry the label `osmesa-full`, which
# CI leaves out (`ctest -LE osmesa-full`) and a plain `ctest` runs. docs/hardening.md has
# the measurements behind the split.
set(GBR_BACKEND_SMOKE_TESTS test_frame_graph_gl test_analytic_pixels test_gbuffer_dump
  test_shading_parity test_display_passes)
file(GLOB GBR_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
foreach(file ${GBR_GL_TESTS})
  gbr_test_executable(${file} "gbr_cli")
  add_dependencies(${GBR_LAST_TEST} gbr)
  set(osmesa_label osmesa-full)
  if(GBR_LAST_TEST IN_LIST GBR_BACKEND_SMOKE_TESTS)
    set(osmesa_label osmesa-smoke)
  endif()
  # One value per property: gtest_discover_tests splits list values into property names.
  # (LP_NUM_THREADS comes from the caller's environment: scripts/sanitize.sh sets it.)
  gtest_discover_tests(${GBR_LAST_TEST} TEST_PREFIX "egl." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GBR_TEST_BACKEND=egl" LABELS egl)
  gtest_discover_tests(${GBR_LAST_TEST} TEST_PREFIX "osmesa." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GBR_TEST_BACKEND=osmesa" LABELS ${osmesa_label})
endforeach()

# The stress suite: hostile scenes against the reference, GL tests like tier 2 (the OSMesa
# copy is `osmesa-full`: the same code through the other front end).
file(GLOB GBR_STRESS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stress/test_*.cpp)
foreach(file ${GBR_STRESS_TESTS})
  gbr_test_executable(${file} "gbr_cli")
  add_dependencies(${GBR_LAST_TEST} gbr)
  gtest_discover_tests(${GBR_LAST_TEST} TEST_PREFIX "egl.stress." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GBR_TEST_BACKEND=egl" LABELS egl)
  gtest_discover_tests(${GBR_LAST_TEST} TEST_PREFIX "osmesa.stress." DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GBR_TEST_BACKEND=osmesa" LABELS osmesa-full)
endforeach()

# Tier 3: the command line, driven as a user would (exit codes, atomic writes, outputs).
file(GLOB GBR_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(script ${GBR_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  string(REGEX REPLACE "^test_" "" name ${name})
  add_test(NAME cli.${name}
    COMMAND bash ${script} $<TARGET_FILE:gbr> ${CMAKE_SOURCE_DIR} ${GBR_GLTF_SAMPLES})
  # COST: the CLI scripts are the suite's longest tests (10-35 s, many gbr processes each);
  # CTest starts the costliest first, so they overlap the many short GL tests instead of
  # running alone at the end.
  set_tests_properties(cli.${name} PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "LP_NUM_THREADS=2" COST 100)
endforeach()

# The Slurm job-array scripts (scripts/slurm/) on a one-node cluster the test starts and stops
# itself (tests/slurm/one_node_cluster.sh); skipped where Slurm cannot run (not root, slurm-wlm
# or munge missing). COST as the CLI scripts: it is as long, and mostly waits on its jobs.
add_test(NAME slurm.scripts
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_scripts.sh $<TARGET_FILE:gbr> ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm.scripts PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "LP_NUM_THREADS=2" COST 100)

# Tier 4: the viewer. Its input handling needs no window; the command itself runs under a
# virtual display of its own (run_under_xvfb.sh; skipped when xvfb-run is missing).
gbr_test_executable(${CMAKE_CURRENT_SOURCE_DIR}/viewer/test_viewer_state.cpp "gbr_viewer")
gtest_discover_tests(${GBR_LAST_TEST} TEST_PREFIX "viewer." DISCOVERY_TIMEOUT 60)
gbr_test_executable(${CMAKE_CURRENT_SOURCE_DIR}/viewer/test_view_command.cpp "gbr_cli")
add_dependencies(${GBR_LAST_TEST} gbr)
add_test(NAME viewer.command
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_under_xvfb.sh $<TARGET_FILE:${GBR_LAST_TEST}>)
set_tests_properties(viewer.command PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "LP_NUM_THREADS=2" COST 100)
