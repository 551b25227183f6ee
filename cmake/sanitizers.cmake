# Sanitized and fuzzing builds (scripts/test-sanitizers.sh uses both).
#
# STRIDE_SANITIZE: a -fsanitize= list for every target, e.g. "address,undefined"
# or "thread". Every report fails the run: UBSan does not recover. Simbody,
# yaml-cpp and NLopt are Debian's uninstrumented libraries; ASan and UBSan work
# with them, and TSan sees only the instrumented (stride) side.
#
# Either one turns the Python module off by default (STRIDE_PYTHON,
# CMakeLists.txt): python3 is not instrumented.
#
# STRIDE_FUZZ (clang only): adds libFuzzer's coverage instrumentation to every
# target and builds the harnesses in fuzz/. Use together with
# STRIDE_SANITIZE=address,undefined so that a fuzzed input that corrupts
# memory or hits undefined behaviour is a finding.
set(STRIDE_SANITIZE "" CACHE STRING "Sanitizers for every target (-fsanitize= list), empty for none")
option(STRIDE_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang)" OFF)

if(STRIDE_SANITIZE)
  # -g1: line numbers in reports at little build cost.
  add_compile_options(-fsanitize=${STRIDE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all -g1)
  add_link_options(-fsanitize=${STRIDE_SANITIZE})
endif()

if(STRIDE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "STRIDE_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
