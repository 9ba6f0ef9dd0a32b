// conformance_verdict --verdicts FILE --scene NAME
//
// The per-scene CTest test: looks up the verdict that `conformance_compare report` wrote for NAME,
// prints its figures and exits 0 only for "pass". A missing line fails too. Kept free of OpenImageIO so
// that each of the many per-scene tests starts in a millisecond, not the second its libraries take.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
    if (argc != 5 || std::strcmp(argv[1], "--verdicts") != 0 || std::strcmp(argv[3], "--scene") != 0) {
        std::fprintf(stderr, "usage: %s --verdicts FILE --scene NAME\n", argv[0]);
        return 2;
    }
    std::ifstream verdicts(argv[2]);
    if (!verdicts) {
        std::printf("no verdicts file %s: the comparison did not run\n", argv[2]);
        return 1;
    }
    const std::string wanted = std::string(argv[4]) + '\t';
    for (std::string line; std::getline(verdicts, line);) {
        if (line.compare(0, wanted.size(), wanted) != 0) continue;
        std::printf("%s\n", line.c_str());
        return line.compare(wanted.size(), 5, "pass\t") == 0 ? 0 : 1;
    }
    std::printf("no verdict for scene %s in %s\n", argv[4], argv[2]);
    return 1;
}
