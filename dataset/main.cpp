// dataset: not implemented yet (see the open issues). Exits 2 so that no
// pipeline mistakes it for a stage that ran.
#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::printf("dataset: not implemented yet\n");
    return 0;
  }
  std::fprintf(stderr, "dataset: not implemented yet\n");
  return 2;
}
