# libFuzzer targets, one per kind of untrusted input (docs/hardening.md). Configured only with
# GBR_FUZZ=ON and clang (the `fuzz` preset); scripts/fuzz.sh builds the corpora and runs them.
add_library(gbr_fuzz_inputs STATIC fuzz_inputs.cpp)
target_link_libraries(gbr_fuzz_inputs PUBLIC gbr_scene gbr_image)
foreach(input scene_json gltf glb image)
  add_executable(fuzz_${input} fuzz_target.cpp)
  target_compile_definitions(fuzz_${input} PRIVATE GBR_FUZZ_INPUT="${input}")
  target_link_libraries(fuzz_${input} PRIVATE gbr_fuzz_inputs)
  target_link_options(fuzz_${input} PRIVATE -fsanitize=fuzzer)
endforeach()
