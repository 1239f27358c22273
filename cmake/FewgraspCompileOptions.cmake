# Warnings for every fewgrasp target, and the optional sanitizer build.
add_library(fewgrasp_warnings INTERFACE)
target_compile_options(fewgrasp_warnings INTERFACE -Wall -Wextra -Wpedantic)
# -DFEWGRASP_SANITIZE=ON: AddressSanitizer and UndefinedBehaviorSanitizer on every target.
# -DFEWGRASP_FUZZ=ON (clang): the same, plus libFuzzer's coverage instrumentation
# (fuzzer-no-link) on every target, so that one build serves both the libFuzzer harnesses of
# tests/fuzz (which alone link -fsanitize=fuzzer) and the test suite: in a program without
# libFuzzer the coverage hooks fall back to the sanitizer runtime's empty defaults.
# scripts/fuzz.sh and scripts/sanitize.sh share such a build (build-sanitize/).
if(FEWGRASP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(FEWGRASP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
