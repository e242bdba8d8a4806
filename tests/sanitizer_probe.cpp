// One error of the kind the sanitizer build must stop, chosen by the
// argument. The tests sanitizer_stops_* (SALTBED_SANITIZE builds only) run
// it and pass only on the sanitizer's report with the program stopped
// there: if the sanitizers ever stopped reporting, or reported and went on
// (UBSan does unless told -fno-sanitize-recover), those tests would fail
// instead of every other test passing silently.

#include <cstdio>
#include <cstring>
#include <limits>

namespace {

// Operands read through volatile, so that the compiler can neither fold
// the error away nor prove it at compile time.
volatile int g_largest_int = std::numeric_limits<int>::max();
volatile double g_huge = 1e300;
volatile int g_past_the_end = 4;
volatile int g_odd_offset = 1;
int* volatile g_kept = nullptr;

int signed_overflow() { return g_largest_int + 1; }

int float_cast_overflow() { return static_cast<int>(g_huge); }

int misaligned_load() {
  alignas(8) unsigned char bytes[16] = {};
  int value = 0;
  // A deliberately misaligned int*: what UBSan's alignment check exists for.
  const int* misaligned = reinterpret_cast<const int*>(bytes + g_odd_offset);
  value = *misaligned;
  return value;
}

int heap_buffer_overflow() {
  // Through a volatile pointer, so that UBSan's object-size check, which
  // would see the new[] and report first, leaves it to AddressSanitizer.
  int* volatile values = new int[4]();
  const int value = values[g_past_the_end];
  delete[] values;
  return value;
}

int use_after_free() {
  int* values = new int[4]();
  delete[] values;
  return values[g_past_the_end - 4];
}

int leak() {
  g_kept = new int[64]();
  g_kept = nullptr;  // the only pointer to it, dropped: LeakSanitizer reports at exit
  return 0;
}

struct Probe {
  const char* name;
  int (*run)();
};

constexpr Probe kProbes[] = {
    {"signed-overflow", signed_overflow}, {"float-cast-overflow", float_cast_overflow},
    {"misaligned-load", misaligned_load}, {"heap-buffer-overflow", heap_buffer_overflow},
    {"use-after-free", use_after_free},   {"leak", leak},
};

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2) {
    for (const Probe& probe : kProbes) {
      if (std::strcmp(argv[1], probe.name) == 0) {
        const int value = probe.run();
        std::printf("the sanitizers let %s through (%d)\n", probe.name, value);
        return 0;
      }
    }
  }
  std::fprintf(stderr, "usage: saltbed_sanitizer_probe signed-overflow|float-cast-overflow|"
                       "misaligned-load|heap-buffer-overflow|use-after-free|leak\n");
  return 2;
}
