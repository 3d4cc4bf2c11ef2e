// libFuzzer target: the 1973 card-deck reader.
//
// Any text is either a deck (parse_deck returns) or refused with an
// InputError; anything else (another exception, a crash, a leak, undefined
// behaviour, a hang) is a finding. A refusal must also say something: at
// least one problem, each naming the file.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "paraload/io/deck/deck_reader.hpp"
#include "paraload/io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const paraload::Deck deck = paraload::parse_deck(text, "fuzz.deck");
        if (deck.runs.empty()) std::abort();  // a deck has at least one run
    } catch (const paraload::InputError& e) {
        if (e.problems().empty()) std::abort();
        for (const auto& p : e.problems())
            if (p.file != "fuzz.deck" || p.message.empty()) std::abort();
    }
    return 0;
}
