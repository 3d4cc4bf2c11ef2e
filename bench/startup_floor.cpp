// What `paraload run` costs before any of its own work: a C++ program linked
// as the command is (the C++ runtime in, libc and libm shared, non-PIE),
// that reads the deck the way the command does (std::ifstream, whole) and
// writes as many bytes as the listing to standard output through std::cout
// in the stdio buffer's 4 KiB pieces, computing nothing. command_bench
// spawns it beside the command (docs/numerics.md, "Start-up"): the run can
// take no less than this plus its own work.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: startup_floor DECK BYTES\n";
        return 2;
    }
    std::ifstream in(argv[1], std::ios::binary);
    const std::string deck((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) return 1;
    long left = std::strtol(argv[2], nullptr, 10);
    // One line of printable text repeated, formed from the deck so that the
    // compiler cannot take the writes for constants; libm is called once so
    // that it is loaded and bound as in the command.
    static char block[4096];
    for (std::size_t i = 0; i < sizeof block; ++i)
        block[i] = (i % 100 == 99) ? '\n' : deck.empty() ? ' ' : deck[i % deck.size()];
    block[0] = static_cast<char>('0' + static_cast<int>(std::atan2(deck.size(), 1.0)) % 10);
    while (left > 0) {
        const long n = left < static_cast<long>(sizeof block) ? left : sizeof block;
        std::cout.write(block, n);
        left -= n;
    }
    std::cout.flush();
    return std::cout ? 0 : 1;
}
