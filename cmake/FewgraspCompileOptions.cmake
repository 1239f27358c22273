# Warnings for every fewgrasp target, and the optional sanitizer build.
add_library(fewgrasp_warnings INTERFACE)
target_compile_options(fewgrasp_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(FEWGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer harnesses (tests/fuzz): everything instrumented for coverage, ASan and UBSan; the
# harnesses themselves link -fsanitize=fuzzer.
if(FEWGRASP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
