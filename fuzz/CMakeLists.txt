# libFuzzer harnesses of the loaders (README.md here). Built with
# -DSTRIDE_FUZZ=ON -DSTRIDE_SANITIZE=address,undefined and clang; run by
# scripts/test-sanitizers.sh for a fixed time each on fuzz/corpus/<name>/.
function(stride_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_compile_definitions(fuzz_${name} PRIVATE STRIDE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

stride_fuzzer(model LIBS stride_model stride_common)
stride_fuzzer(solution LIBS stride_simulate stride_model stride_common)
stride_fuzzer(experiment LIBS stride_optimize stride_common)
stride_fuzzer(csv LIBS stride_common)
stride_fuzzer(sto LIBS stride_common)
