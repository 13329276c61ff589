# FOOTNAV_FUZZ: every library is built with libFuzzer's coverage instrumentation and with
# AddressSanitizer + UndefinedBehaviorSanitizer, so a fuzz target sees inside the code it
# calls. Included from the top-level CMakeLists.txt before any target is defined.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FOOTNAV_FUZZ needs clang with libFuzzer (Debian: clang-14 libclang-rt-14-dev); "
                      "configure with the 'fuzz' preset or -DCMAKE_CXX_COMPILER=clang++-14")
endif()
# No vptr check: it needs type information, and the core is built without RTTI (as on the device).
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all
                    -fno-omit-frame-pointer -g)
add_link_options(-fsanitize=address,undefined)
