// Writes a fresh manifest.json for an output folder, as a tool that edits
// a finished folder and then describes it again would. The reliability
// tests use it to reach the checks that come after the manifest's: an
// edited shard whose manifest agrees with it must still be refused by its
// rows' own checks (merge's whole-number columns).
//   saltbed_reseal_manifest <folder>

#include <cstdio>
#include <exception>

#include "saltbed/io/folder_manifest.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: saltbed_reseal_manifest <folder>\n");
    return 2;
  }
  try {
    saltbed::io::write_manifest(argv[1]);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "saltbed_reseal_manifest: %s\n", error.what());
    return 1;
  }
  return 0;
}
