#pragma once
/// @file Making glibc's malloc keep freed memory, so that torch's many large temporary tensors
/// do not cost a page-fault storm each.

namespace fewgrasp {

/// Starts the program again (execv of /proc/self/exe with the same arguments) with
/// MALLOC_TOP_PAD_=256 MiB in its environment, unless that variable or GLIBC_TUNABLES is set
/// already. Returns normally when nothing is to be done or the re-exec fails.
///
/// Why: libtorch frees each intermediate tensor at once; with glibc's defaults the heap then
/// shrinks and the next allocation faults freshly zeroed pages back in. A 256 MiB top pad keeps
/// that memory. Only the environment route works: mallopt(M_TOP_PAD) also switches off glibc's
/// dynamic mmap threshold, which costs more than the pad saves. Measured on the 2-core VM
/// (2026-12-16, 30 IGML compact meta-steps): 8.6 s -> 5.3 s wall, system time 5.0 -> 2.8 s;
/// mallopt variants 7.2 s or worse.
void reexecWithMallocTopPad(char** argv);

}  // namespace fewgrasp
