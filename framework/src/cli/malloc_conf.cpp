// jemalloc's settings for the `fewgrasp` program, which links jemalloc in place of glibc's
// malloc (framework/CMakeLists.txt).
//
// Why: libtorch frees every intermediate tensor at once and asks for a new one a moment later.
// glibc serves blocks above its mmap threshold (at most 32 MiB) with a fresh mmap each time, so
// GR-ConvNet's 51 MB activations (8 x 32 x 224 x 224 floats) were page-faulted and zeroed again
// on every layer of every step; smaller blocks had the same fate whenever the heap top was
// trimmed. jemalloc keeps freed pages for reuse; with decay switched off it never hands them
// back, so memory stays at the run's peak. Measured on the 2-core VM (2026-12-16, one thread):
// GR-ConvNet training 29 s -> 8.5 s per batch of 8 (minor page faults 4.9 M -> 0.49 M for three
// steps); 60 IGML compact meta-steps unchanged at ~10 s (glibc with a 256 MiB MALLOC_TOP_PAD_,
// the previous remedy, was as fast there, but could not help blocks above the mmap threshold).
// MALLOC_CONF in the environment still overrides these settings.
extern "C" {
// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables): jemalloc reads this symbol.
const char* malloc_conf = "dirty_decay_ms:-1,muzzy_decay_ms:-1";
}
