// Catch2's runner. With the fuzz targets in the program (the sanitizer
// preset, PME_TEST_FUZZ_TARGETS), `pme_tests --fuzz=NAME [libFuzzer's
// options and corpus folders]` runs libFuzzer on fuzz/NAME.cpp's entry
// point instead of the tests (scripts/fuzz.sh).
#ifdef PME_TEST_FUZZ_TARGETS
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>

int pme_fuzz_readers(const std::uint8_t* data, std::size_t size);
int pme_fuzz_algorithms(const std::uint8_t* data, std::size_t size);
extern "C" int LLVMFuzzerRunDriver(int* argc, char*** argv, int (*target)(const std::uint8_t*, std::size_t));

int main(int argc, char** argv)
{
  if(argc > 1 && std::strncmp(argv[1], "--fuzz=", 7) == 0)
  {
    const char* name = argv[1] + 7;
    int (*target)(const std::uint8_t*, std::size_t) = nullptr;
    if(std::strcmp(name, "fuzz_readers") == 0) target = &pme_fuzz_readers;
    if(std::strcmp(name, "fuzz_algorithms") == 0) target = &pme_fuzz_algorithms;
    if(target == nullptr)
    {
      std::fprintf(stderr, "pme_tests: no fuzz target '%s' (--fuzz=fuzz_readers or --fuzz=fuzz_algorithms)\n", name);
      return 2;
    }
    // libFuzzer reads its options after the program's name
    argv[1] = argv[0];
    ++argv;
    --argc;
    return LLVMFuzzerRunDriver(&argc, &argv, target);
  }
  return Catch::Session().run(argc, argv);
}
#else
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
#endif
