# THICKEN_SANITIZE builds every library, test and the thicken executable with sanitizers
# (scripts/ci_sanitizers.sh, scripts/ci_fuzz.sh, docs/fuzzing.md):
#   address  AddressSanitizer + UndefinedBehaviorSanitizer (GCC or clang). UBSan does not recover:
#            the first report aborts the process, so it fails its test.
#   thread   ThreadSanitizer. Needs clang and LLVM's libomp: GCC's libgomp is not instrumented, and
#            TSan would report its barriers as races. Run with OMP_TOOL_LIBRARIES=libarcher.so so
#            that TSan also sees OpenMP's own synchronisation (scripts/ci_sanitizers.sh).
#   fuzz     ASan + UBSan + libFuzzer's coverage instrumentation (clang), and the libFuzzer
#            targets of tests/fuzz.
set(THICKEN_SANITIZE "" CACHE STRING "Sanitizers: empty (none), address, thread or fuzz")
set_property(CACHE THICKEN_SANITIZE PROPERTY STRINGS "" address thread fuzz)
if(THICKEN_SANITIZE)
  if(THICKEN_SANITIZE STREQUAL "address")
    set(_san -fsanitize=address,undefined -fno-sanitize-recover=all)
  elseif(THICKEN_SANITIZE STREQUAL "thread")
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "THICKEN_SANITIZE=thread needs clang (-DCMAKE_CXX_COMPILER=clang++): "
                          "GCC's libgomp is not built with ThreadSanitizer")
    endif()
    set(_san -fsanitize=thread)
  elseif(THICKEN_SANITIZE STREQUAL "fuzz")
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "THICKEN_SANITIZE=fuzz needs clang (-DCMAKE_CXX_COMPILER=clang++): libFuzzer is clang's")
    endif()
    set(_san -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  else()
    message(FATAL_ERROR "THICKEN_SANITIZE='${THICKEN_SANITIZE}': expected address, thread or fuzz")
  endif()
  # -O1, the sanitizers' usual level: instrumented -O3 builds take several times longer to
  # compile, for reports no different. -march and -ffp-contract stay, so the same SIMD paths run.
  string(REPLACE "-O3" "-O1" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
  # Frame pointers and line tables for readable reports.
  add_compile_options(${_san} -fno-omit-frame-pointer -g)
  add_link_options(${_san})
  message(STATUS "thicken: sanitizers ${_san}")
endif()
