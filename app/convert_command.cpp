// paraload convert: a 1973 card deck to a TOML case file (every run).
#include <cerrno>
#include <iostream>

#include "commands.hpp"
#include "output_file.hpp"
#include "output_paths.hpp"
#include "paraload/io/case/case_writer.hpp"
#include "paraload/io/deck/deck_reader.hpp"

namespace paraload::app {

int convert_command(const ConvertArgs& a) {
    const Deck deck = read_deck_file(a.deck);
    const std::string text = convert_deck_to_toml(deck);
    if (a.output.empty() || a.output == "-") {
        std::cout << text << std::flush;
        if (!std::cout) throw OutputError("standard output", os_reason(errno));
        return kExitOk;
    }
    check_distinct({{{"the deck", a.deck}, identity_of(a.deck)}}, {{"-o", a.output}});
    OutputFile out(a.output);
    out.stream() << text;
    out.commit();
    std::cerr << a.deck << ": " << deck.runs.size() << " run(s) written to " << a.output << '\n';
    return kExitOk;
}

}  // namespace paraload::app
