// Links every header's own translation unit; reports how many headers were compiled.
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 0;
  std::printf("%d public headers compiled on their own\n", count);
  return count > 0 ? 0 : 1;
}
