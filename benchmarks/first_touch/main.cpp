// zsweep_first_touch: what the first write to a page costs, for fresh memory and for memory this
// process freed a moment ago or a while ago, with 4 KiB and with transparent huge pages. On a
// virtual machine that reports free memory to its host (Linux free page reporting through
// virtio-balloon), a freed block is handed back after a delay and faulting it in again costs what
// fresh memory costs; memory reused before then costs far less. This is why a frame that reuses
// what the previous phase freed can be faster than one that touches new memory, and why a
// renderer keeps its buffers across frames.
#include <sys/mman.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

// Maps `bytes`, writes one byte per 4 KiB page, unmaps; returns the seconds the writes took.
double touch_once(std::size_t bytes, bool huge) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) {
    std::perror("zsweep_first_touch: mmap");
    std::exit(1);
  }
  madvise(p, bytes, huge ? MADV_HUGEPAGE : MADV_NOHUGEPAGE);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < bytes; i += 4096) static_cast<volatile char*>(p)[i] = 1;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  munmap(p, bytes);
  return s;
}

int usage(int code) {
  std::fprintf(code ? stderr : stdout,
               "usage: zsweep_first_touch [--mib N] [--rest S]\n\n"
               "Writes N MiB (default 512) page by page five times, each time freshly mapped, and prints\n"
               "milliseconds per GiB: first in a new process, twice right after unmapping the previous\n"
               "block, twice after resting S seconds (default 5) — once with 4 KiB pages, once with\n"
               "transparent huge pages (madvise).\n");
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t mib = 512;
  unsigned rest = 5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(0);
    if ((a == "--mib" || a == "--rest") && i + 1 < argc) {
      char* end = nullptr;
      const unsigned long v = std::strtoul(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || (a == "--mib" && v == 0)) {
        std::fprintf(stderr, "zsweep_first_touch: %s needs a %s integer, got '%s'\n", a.c_str(),
                     a == "--mib" ? "positive" : "non-negative", argv[i]);
        return 2;
      }
      if (a == "--mib") mib = v;
      else rest = static_cast<unsigned>(v);
      continue;
    }
    std::fprintf(stderr, "zsweep_first_touch: unknown argument '%s'\n", a.c_str());
    return usage(2);
  }
  const std::size_t bytes = mib << 20;
  const double per_gib = 1e3 * 1024.0 / static_cast<double>(mib);
  std::printf("pages first-touch ms/GiB (%zu MiB a block): new, just freed, just freed, rested %us, rested %us\n",
              mib, rest, rest);
  for (const bool huge : {false, true}) {
    std::printf("%-5s", huge ? "2MiB" : "4KiB");
    for (int k = 0; k < 5; ++k) {
      if (k >= 3) sleep(rest);  // the last two after resting
      std::printf(" %8.1f", touch_once(bytes, huge) * per_gib);
    }
    std::printf("\n");
  }
}
