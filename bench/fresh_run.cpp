// One fresh run of the pipeline on one file, stage by stage, as the CLI does
// it once per process: thread CPU time and page faults of each stage (a
// fresh process touches every page afresh, and on a virtual machine a fault
// costs the time of tens of thousands of instructions). With --keep-freed,
// glibc keeps freed memory as the CLI's main() asks it to.
//
//   build/fresh_run FILE [--keep-freed]
#include <malloc.h>
#include <sys/resource.h>

#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>

#include "alphadecomp/alphadecomp.hpp"
#include "alphadecomp/io.hpp"
#include "alphadecomp/report.hpp"

namespace {

long faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
}

struct Mark {
  double ms = cpu_ms();
  long pages = faults();
};

void report(const char* stage, Mark& last) {
  const Mark now;
  std::printf("%-10s %8.2f ms %6ld faults\n", stage, now.ms - last.ms, now.pages - last.pages);
  last = now;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace alphadecomp;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE [--keep-freed]\n", argv[0]);
    return 2;
  }
  if (argc > 2 && std::strcmp(argv[2], "--keep-freed") == 0) {
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
  }
  std::printf("%-10s %8s    %6ld faults before main's first stage\n", "start", "", faults());
  Mark m;
  const PolygonSet set = load(argv[1]);
  report("read", m);
  const Shape shape = normalize(set.front());
  report("normalize", m);
  const FeatureOptions fo;
  const SampledBridges sampled = sample_bridges(shape, fo);
  report("sources", m);
  const PocketHierarchy h = pocket_hierarchy(shape, sampled.alphas, sampled.bridges);
  report("hierarchy", m);
  const DecomposeOptions dopt;
  const Decomposition d = decompose(shape, h.features, dopt);
  report("cuts", m);
  const std::string json = decomposition_json(argv[1], shape, h.features, fo, dopt, d, Timings{});
  report("json", m);
  std::printf("%zu components, %zu bytes of JSON\n", d.components.size(), json.size());
}
