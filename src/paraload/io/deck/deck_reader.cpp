#include "paraload/io/deck/deck_reader.hpp"

#include "paraload/io/read_input_file.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <utility>

#include "paraload/input/schema.hpp"
#include "paraload/input/validation.hpp"
#include "paraload/io/deck/fortran_field.hpp"

namespace paraload {

namespace {

constexpr int kColumns = 80;
constexpr int kFieldWidth = 10;
constexpr int kFieldsPerCard = kColumns / kFieldWidth;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return buf;
}

std::string indexed(const std::string& name, int i) {
    return name + "(" + std::to_string(i) + ")";
}

std::string indexed(const std::string& name, int i, int j) {
    return name + "(" + std::to_string(i) + "," + std::to_string(j) + ")";
}

std::string columns(int first, int last) {
    return "columns " + std::to_string(first) + "-" + std::to_string(last);
}

std::string join(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
    return s;
}

bool blank(std::string_view s) {
    return s.find_first_not_of(' ') == std::string_view::npos;
}

std::string trim_right(std::string_view s) {
    const auto last = s.find_last_not_of(' ');
    return last == std::string_view::npos ? std::string() : std::string(s.substr(0, last + 1));
}

// One card as read: its first 80 columns, blank-padded.
struct Card {
    int number = 0;
    std::string columns;  // exactly 80 characters
    bool usable = true;   // false when a tab or control character makes the columns meaningless
};

// Thrown inside the parser when the deck stops making sense (a missing card);
// the problems collected so far are reported with it.
struct Stop {};

// Name -> card number, for the messages of validate_case(). A flat vector
// in the order the cards are read, searched from the end (the last card set
// for a name wins, as a map's assignment did): it is read only for the
// fields a problem names, and a std::map of a deck's thousand-odd fields
// is a node per field of fresh heap, page faults of a cold run
// (docs/numerics.md, "Start-up").
class CardMap {
  public:
    void set(std::string name, int card) { entries_.emplace_back(std::move(name), card); }
    void reserve(std::size_t n) { entries_.reserve(n); }
    // The card last set for `name`, or nullptr.
    const int* find(const std::string& name) const {
        for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
            if (it->first == name) return &it->second;
        return nullptr;
    }

  private:
    std::vector<std::pair<std::string, int>> entries_;
};

class DeckParser {
  public:
    DeckParser(std::string_view text, std::string file) : file_(std::move(file)) {
        // The common cards' fields: eight 8 x 16 tables, the arrays, the titles.
        common_cards_.reserve(8 * 128 + 256);
        std::size_t start = 0;
        while (start < text.size()) {
            auto end = text.find('\n', start);
            if (end == std::string_view::npos) end = text.size();
            auto line = text.substr(start, end - start);
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            lines_.emplace_back(line);
            start = end + 1;
        }
    }

    Deck parse() {
        try {
            if (std::all_of(lines_.begin(), lines_.end(),
                            [](std::string_view l) { return l.empty() || blank(l); })) {
                add(1, {},
                    "expected ATMOS (text card: the atmosphere's name), found " +
                        std::string(lines_.empty() ? "an empty file"
                                                   : "a file of blank lines only"));
                throw Stop{};
            }
            read_common();
            read_runs();
        } catch (const Stop&) {
            throw InputError(problems_, dropped_);
        }
        if (!problems_.empty()) throw InputError(problems_, dropped_);
        return build();
    }

  private:
    // --- The cards as read (phase 1) ---------------------------------------

    struct RawRun {
        int first_card = 0;
        std::map<std::string, double> value;
        std::string header, condition;
        CardMap cards;
    };

    void add(int card, std::string field, std::string message) {
        // Problems are found in card order: past the ones reported, count only.
        if (problems_.size() >= kMaxReportedProblems) {
            ++dropped_;
            return;
        }
        problems_.push_back(InputProblem{file_, card > 0 ? "card " + std::to_string(card) : "",
                                         std::move(field), std::move(message)});
    }

    // The next card; a missing card stops the parse.
    Card take(const std::string& expected, const std::string& at_end = "") {
        const int number = static_cast<int>(next_) + 1;
        if (next_ >= lines_.size()) {
            add(number, {}, "expected " + expected + ", found end of file" + at_end);
            throw Stop{};
        }
        const std::string_view raw = lines_[next_++];
        Card card{number, std::string(kColumns, ' '), true};
        for (std::size_t i = 0; i < raw.size(); ++i) {
            const auto byte = static_cast<unsigned char>(raw[i]);
            if (byte == '\t') {
                add(number, {},
                    "expected blanks, found a tab in column " + std::to_string(i + 1) +
                        " (cards have fixed columns: replace the tab with blanks)");
                card.usable = false;
                break;
            }
            if (byte < 0x20 || byte > 0x7E) {
                char buf[8];
                std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(byte));
                add(number, {},
                    std::string("expected printable ASCII characters, found the byte ") + buf +
                        " in column " + std::to_string(i + 1) + " (a card holds 80 ASCII columns)");
                card.usable = false;
                break;
            }
        }
        if (raw.size() > static_cast<std::size_t>(kColumns) &&
            !blank(std::string_view(raw).substr(kColumns))) {
            add(number, {},
                "expected at most 80 columns, found " +
                    std::to_string(raw.find_last_not_of(' ') + 1) +
                    " columns (the card is longer than 80 columns)");
        }
        card.columns.replace(0, std::min<std::size_t>(raw.size(), kColumns), raw, 0, kColumns);
        return card;
    }

    std::string_view field_text(const Card& card, int k) const {
        return std::string_view(card.columns)
            .substr(static_cast<std::size_t>(k) * kFieldWidth, kFieldWidth);
    }

    // Field k (0-based) of a numeric card; 0 when it does not read (the
    // problem is recorded and the deck is refused after the parse).
    double field(const Card& card, int k, const std::string& name) {
        if (!card.usable) return 0;
        const auto text = field_text(card, k);
        const auto f = parse_fortran_field(text);
        if (f.ok()) return *f.value;
        add(card.number, name,
            "expected a number (F10.0, " + columns(k * kFieldWidth + 1, (k + 1) * kFieldWidth) +
                "), found \"" + std::string(text) + "\": " + f.reason);
        return 0;
    }

    // The unused columns of a card must be blank: FORTRAN would skip them.
    void unused_blank(const Card& card, int used_fields, const std::string& holds) {
        if (!card.usable || used_fields >= kFieldsPerCard) return;
        const auto rest = std::string_view(card.columns).substr(used_fields * kFieldWidth);
        if (blank(rest)) return;
        add(card.number, {},
            "expected blank " + columns(used_fields * kFieldWidth + 1, kColumns) +
                " (the card holds only " + holds + "), found \"" + clip(trim_right(rest)) + "\"");
    }

    std::vector<double> numeric_card(const Card& card, const std::vector<std::string>& names,
                                     CardMap& cards) {
        std::vector<double> v;
        for (std::size_t k = 0; k < names.size(); ++k) {
            v.push_back(field(card, static_cast<int>(k), names[k]));
            cards.set(names[k], card.number);
        }
        unused_blank(card, static_cast<int>(names.size()), join(names));
        return v;
    }

    std::string text_card(const std::string& name, const std::string& expected, CardMap& cards) {
        const Card card = take(name + " (text card: " + expected + ")");
        cards.set(name, card.number);
        return card.usable ? trim_right(card.columns) : std::string();
    }

    // A FORTRAN array read 8 values a card.
    std::vector<double> array(const std::string& name, int n) {
        std::vector<double> v;
        for (int first = 1; first <= n; first += kFieldsPerCard) {
            const int last = std::min(n, first + kFieldsPerCard - 1);
            std::vector<std::string> names;
            for (int i = first; i <= last; ++i) names.push_back(indexed(name, i));
            const Card card = take(names.front() + "-" + names.back());
            if (first == 1) common_cards_.set(name, card.number);
            const auto values = numeric_card(card, names, common_cards_);
            v.insert(v.end(), values.begin(), values.end());
        }
        return v;
    }

    // ((CC(I,J),J=1,16),I=1,8): Mach row I, angle of attack J, 16 cards.
    std::vector<double> coefficient_table(const std::string& name) {
        std::vector<double> v;
        for (int i = 1; i <= static_cast<int>(kMachRows); ++i) {
            for (int half = 0; half < 2; ++half) {
                std::vector<std::string> names;
                for (int j = half * 8 + 1; j <= half * 8 + 8; ++j) {
                    names.push_back(indexed(name, i, j));
                }
                const Card card = take(names.front() + "-" + names.back());
                if (i == 1 && half == 0) common_cards_.set(name, card.number);
                const auto values = numeric_card(card, names, common_cards_);
                v.insert(v.end(), values.begin(), values.end());
            }
        }
        return v;
    }

    void read_common() {
        atmos_ = text_card("ATMOS", "the atmosphere's name", common_cards_);
        timei_ = text_card("TIMEI", "title of the inflation-time table", common_cards_);
        areai_ = text_card("AREAI", "title of the drag-area table", common_cards_);
        // The arrays and tables, in the order and sizes of the schema's deck fields.
        for (const InputRow* r : deck_order()) {
            if (r->deck.run_card != 0) continue;
            const std::string name(r->fortran);
            if (r->kind == InputKind::column) arrays_[name] = array(name, r->deck.values);
            if (r->kind == InputKind::grid) arrays_[name] = coefficient_table(name);
        }
    }

    // The run's numeric cards 1-9, each its fields' FORTRAN names in
    // order: from the input schema's deck fields.
    static const std::vector<std::vector<std::string>>& case_cards() {
        static const std::vector<std::vector<std::string>> cards = [] {
            std::vector<std::vector<std::string>> v;
            for (const InputRow* r : deck_order()) {
                if (r->deck.run_card == 0 || r->kind == InputKind::text) continue;
                if (static_cast<int>(v.size()) < r->deck.run_card) v.resize(r->deck.run_card);
                auto& card = v[r->deck.run_card - 1];
                if (static_cast<int>(card.size()) < r->deck.field) card.resize(r->deck.field);
                card[r->deck.field - 1] = std::string(r->fortran);
            }
            return v;
        }();
        return cards;
    }

    void read_runs() {
        const auto& layout = case_cards();
        const std::string x_card = join(layout.front());
        for (int run = 1;; ++run) {
            const Card first = take(
                run == 1 ? x_card + " (the first run's initial conditions)"
                         : "the next run's " + x_card + " card or the end card (1. in columns 1-2)",
                run == 1 ? "" : " (the deck has no end card)");
            // The listing's IF(X.EQ.1.): X = 1 ends the deck.
            const auto x =
                first.usable ? parse_fortran_field(field_text(first, 0)) : FortranField{};
            if (x.ok() && *x.value == 1.0) {
                end_card(first, run);
                return;
            }
            RawRun r;
            r.first_card = first.number;
            for (std::size_t c = 0; c < layout.size(); ++c) {
                const Card card = c == 0 ? first : take(join(layout[c]));
                const auto values = numeric_card(card, layout[c], r.cards);
                for (std::size_t k = 0; k < values.size(); ++k) r.value[layout[c][k]] = values[k];
            }
            r.header = text_card("HEADER", "plot title", r.cards);
            r.condition = text_card("CONT", "condition title of the run", r.cards);
            runs_.push_back(std::move(r));
        }
    }

    void end_card(const Card& card, int run) {
        const auto rest = std::string_view(card.columns).substr(kFieldWidth);
        if (!blank(rest)) {
            add(card.number, "X",
                "expected the end card (1. in columns 1-2, the rest blank) or a run's X other "
                "than 1, found X = 1 with \"" +
                    clip(trim_right(rest)) +
                    "\" after it (the 1973 program ends the deck at any card whose X is 1)");
        }
        if (run == 1) {
            add(card.number, {},
                "expected the first run's " + join(case_cards().front()) +
                    " card, found the end card (the deck has no run)");
        }
        for (std::size_t i = next_; i < lines_.size(); ++i) {
            if (!blank(lines_[i])) {
                add(static_cast<int>(i) + 1, {},
                    "expected end of file after the end card (card " + std::to_string(card.number) +
                        "), found a non-blank card (the 1973 program stops reading at the end "
                        "card)");
                return;
            }
        }
    }

    // --- The tables and the cases (phase 2) --------------------------------

    // Number of points of an abscissa array: it ends where the values stop
    // increasing; what follows must be zero padding.
    std::size_t points(const std::string& name, std::vector<InputProblem>& out) {
        const auto& v = arrays_.at(name);
        std::size_t n = 1;
        while (n < v.size() && v[n] > v[n - 1]) ++n;
        for (std::size_t i = n; i < v.size(); ++i) {
            if (v[i] == 0) continue;
            const auto last = indexed(name, static_cast<int>(n));
            std::string message =
                i == n ? "expected a value greater than " + last + " = " + fmt(v[n - 1]) +
                             ", or zeros after the table's last point, found " + fmt(v[i])
                       : "expected zeros after the table's last point " + last + " = " +
                             fmt(v[n - 1]) + ", found " + fmt(v[i]);
            out.push_back({{},
                           {},
                           indexed(name, static_cast<int>(i) + 1),
                           message + " (abscissae out of order)"});
            out_of_order_.insert(name);  // its ordinates are not checked against it
            break;
        }
        return n;
    }

    // Values of an ordinate array, cut to the abscissae's length; nonzero
    // padding is refused.
    std::vector<double> ordinates(const std::string& name, std::size_t n, const std::string& x_name,
                                  std::vector<InputProblem>& out) {
        const auto& v = arrays_.at(name);
        for (std::size_t i = n; i < v.size() && !out_of_order_.count(x_name); ++i) {
            if (v[i] == 0) continue;
            out.push_back({{},
                           {},
                           indexed(name, static_cast<int>(i) + 1),
                           "expected 0 beyond the table's last abscissa " +
                               indexed(x_name, static_cast<int>(n)) + " = " +
                               fmt(arrays_.at(x_name)[n - 1]) + ", found " + fmt(v[i]) +
                               " (value beyond the table's last abscissa)"});
            break;
        }
        return {v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n)};
    }

    std::vector<double> abscissae(const std::string& name, std::size_t n, double scale = 1) {
        const auto& v = arrays_.at(name);
        std::vector<double> x;
        for (std::size_t i = 0; i < n; ++i) x.push_back(v[i] * scale);
        return x;
    }

    Table2D coefficients(const std::string& name, const std::string& mach, std::size_t nm,
                         const std::string& alpha, std::size_t na, std::vector<InputProblem>& out) {
        Table2D t{abscissae(mach, nm), abscissae(alpha, na, kRadPerDeg), {}};
        const auto& v = arrays_.at(name);
        bool reported = out_of_order_.count(mach) || out_of_order_.count(alpha);
        for (std::size_t i = 0; i < kMachRows; ++i) {
            for (std::size_t j = 0; j < kAlphaColumns; ++j) {
                const double value = v[i * kAlphaColumns + j];
                if (i < nm && j < na) {
                    t.values.push_back(value);
                } else if (value != 0 && !reported) {
                    out.push_back({{},
                                   {},
                                   indexed(name, static_cast<int>(i) + 1, static_cast<int>(j) + 1),
                                   "expected 0 outside the table's used block of " +
                                       std::to_string(nm) + " Mach numbers (" + mach + ") x " +
                                       std::to_string(na) + " angles of attack (" + alpha +
                                       "), found " + fmt(value)});
                    reported = true;
                }
            }
        }
        return t;
    }

    Case common_case(std::vector<InputProblem>& out) {
        Case c;
        c.titles.atmosphere = atmos_;
        c.titles.time_title = timei_;
        c.titles.area_title = areai_;

        // Each array fills the member of its schema row: an abscissa cut at
        // its last increasing point, the arrays against it to as many values.
        std::map<std::string, std::size_t> n;  // the points of each abscissa
        for (const InputRow* r : deck_order()) {
            if (r->deck.run_card != 0 || r->kind != InputKind::column) continue;
            const std::string name(r->fortran);
            if (r->abscissa.empty()) {
                n[name] = points(name, out);
                // The Mach and angle axes go with the coefficient tables.
                if (!r->path.ends_with(".aero.mach") && !r->path.ends_with(".aero.alpha"))
                    r->access.column(c) = abscissae(name, n[name]);
            } else {
                const std::string x(find_input(r->abscissa)->fortran);
                r->access.column(c) = ordinates(name, n.at(x), x, out);
            }
        }
        // The coefficient tables, on their body's axes (angles in degrees).
        for (const InputRow* r : deck_order()) {
            if (r->deck.run_card != 0 || r->kind != InputKind::grid) continue;
            const std::string body(r->path.substr(0, r->path.find('.')));
            const std::string mach(find_input(body + ".aero.mach")->fortran);
            const std::string alpha(find_input(body + ".aero.alpha")->fortran);
            r->access.grid(c) =
                coefficients(std::string(r->fortran), mach, n.at(mach), alpha, n.at(alpha), out);
        }
        return c;
    }

    // DTP1, DTP2 are read as reals and used as step counts.
    int steps(const RawRun& r, const std::string& name, std::vector<InputProblem>& out) {
        const double v = r.value.at(name);
        if (v >= 1 && v <= INT_MAX && v == std::floor(v)) return static_cast<int>(v);
        out.push_back({{}, {}, name, "expected a whole number of steps ≥ 1, found " + fmt(v)});
        return 1;  // reported here; keeps validate_case from reporting it again
    }

    Case run_case(const Case& common, const RawRun& r, int run_number,
                  std::vector<InputProblem>& out) {
        Case c = common;
        const auto v = [&](const char* name) { return r.value.at(name); };
        c.titles.header = r.header;
        c.titles.condition = r.condition;

        // Each field fills the member of its schema row; angles and rates
        // are degrees on the cards.
        for (const InputRow* row : deck_order()) {
            if (row->deck.run_card == 0) continue;
            const std::string name(row->fortran);
            if (row->kind == InputKind::real) {
                row->access.real(c) =
                    row->angular() ? v(name.c_str()) * kRadPerDeg : v(name.c_str());
            } else if (row->kind == InputKind::integer) {
                // DTP1, DTP2 are read as reals and used as step counts.
                row->access.integer(c) = steps(r, name, out);
            }
        }

        c.origin = {file_, run_number, r.first_card};
        return c;
    }

    // The card of a validate_case() field: "SSPI(3)", "LH1,LH2" (the first
    // name's card), "CCA" (the table's first card).
    int card_of(std::string field, const CardMap& run) const {
        for (int attempt = 0; attempt < 3; ++attempt) {
            if (const int* card = run.find(field)) return *card;
            if (const int* card = common_cards_.find(field)) return *card;
            if (attempt == 0) {
                int depth = 0;
                for (std::size_t i = 0; i < field.size(); ++i) {
                    if (field[i] == '(') ++depth;
                    if (field[i] == ')') --depth;
                    if (field[i] == ',' && depth == 0) {
                        field.resize(i);
                        break;
                    }
                }
            } else {
                field = field.substr(0, field.find('('));
            }
        }
        return 0;
    }

    Deck build() {
        std::vector<std::pair<int, InputProblem>> found;  // (card, problem)
        const auto place = [&](std::vector<InputProblem>& ps, const CardMap& run) {
            for (auto& p : ps) {
                const int card = card_of(p.field, run);
                p.file = file_;
                p.location = card > 0 ? "card " + std::to_string(card) : "";
                found.emplace_back(card, std::move(p));
            }
            ps.clear();
        };

        Deck deck{file_, {}};
        std::vector<InputProblem> ps;
        const Case common = common_case(ps);
        place(ps, {});
        for (std::size_t k = 0; k < runs_.size(); ++k) {
            Case c = run_case(common, runs_[k], static_cast<int>(k) + 1, ps);
            auto checked = validate_case(c);
            ps.insert(ps.end(), checked.begin(), checked.end());
            place(ps, runs_[k].cards);
            deck.runs.push_back(std::move(c));
        }
        if (found.empty()) return deck;

        // Problems of the common part are found again in every run: keep one.
        std::stable_sort(found.begin(), found.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<InputProblem> problems;
        std::set<std::string> seen;
        for (auto& [card, p] : found) {
            if (seen.insert(p.to_string()).second) problems.push_back(std::move(p));
        }
        throw InputError(std::move(problems));
    }

    static constexpr std::size_t kMachRows = 8;
    static constexpr std::size_t kAlphaColumns = 16;

    std::string file_;
    // The deck's lines: views into the text parse_deck() was given, which
    // outlives the parser (no copy of each card on the heap).
    std::vector<std::string_view> lines_;
    std::size_t next_ = 0;
    std::vector<InputProblem> problems_;
    std::size_t dropped_ = 0;  // problems found past the kMaxReportedProblems kept
    CardMap common_cards_;
    std::string atmos_, timei_, areai_;
    std::map<std::string, std::vector<double>> arrays_;
    std::vector<RawRun> runs_;
    std::set<std::string> out_of_order_;  // abscissa arrays refused by points()
};

}  // namespace

Deck parse_deck(std::string_view text, const std::string& file_name) {
    return DeckParser(text, file_name).parse();
}

Deck read_deck_file(const std::string& path) {
    std::string why;
    const auto text = read_input_file(path, why);
    if (!text)
        throw InputError(
            {InputProblem{path, {}, {}, "expected a readable deck file, found " + why}});
    return parse_deck(*text, path);
}

}  // namespace paraload
