#include "paraload/io/output/listing_writer.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "paraload/io/output/fortran_format.hpp"
#include "paraload/run/print_record_builder.hpp"

namespace paraload {
namespace {

// ---------------------------------------------------------------------------
// Records and carriage control

// Writes FORTRAN records: the first character of a record is its carriage
// control ('1' new page, anything else single spacing) and is not printed.
class Printer {
  public:
    explicit Printer(std::ostream& out) : out_(out) {}

    void record(std::string_view rec) {
        if (rec.empty()) {
            out_ << '\n';
            return;
        }
        if (rec.front() == '1') out_ << '\f';
        line(rec.substr(1));
    }

    // `n` empty records (the slashes of a FORMAT).
    void blank(int n = 1) {
        for (int i = 0; i < n; ++i) out_ << '\n';
    }

    // A line of paraload's own (no carriage-control column).
    void line(std::string_view text) {
        const std::size_t end = text.find_last_not_of(' ');
        out_ << (end == std::string_view::npos ? std::string_view{} : text.substr(0, end + 1))
             << '\n';
    }

  private:
    std::ostream& out_;
};

// A text card as FORTRAN's 20A4 holds it: 80 columns.
std::string text_card(std::string_view text) {
    std::string card(text.substr(0, std::min<std::size_t>(text.size(), 80)));
    card.resize(80, ' ');
    return card;
}

// A heading record of FORMAT 50 or BRIDLE's FORMAT 55: after 10X (whose first
// blank is the carriage control) one heading every 10 columns, so that each
// heading starts 5 columns left of the end of its value below.
// The OCR'd listing has 'LT',9X in FORMAT 50 and 'SIG1',5X in BRIDLE's
// FORMAT 55, the only two spacings off this pitch: read as OCR damage.
std::string heading_record(char carriage_control, std::span<const std::string_view> names) {
    std::string rec(1, carriage_control);
    rec += std::string(9, ' ');
    for (std::string_view name : names) {
        std::string cell(name);
        cell.resize(std::max<std::size_t>(cell.size() + 1, 10), ' ');
        rec += cell;
    }
    return rec;
}

// Values `per_line` at a time, each line written with `edit_list` (which
// includes the record's carriage control) and followed by `slashes - 1`
// empty records; `slashes` empty records after the last line, as a FORMAT
// ending in that many slashes prints them.
void write_value_lines(Printer& p, std::string_view edit_list, std::span<const double> values,
                       std::size_t per_line, int slashes) {
    for (std::size_t first = 0; first < values.size(); first += per_line) {
        const std::size_t n = std::min(per_line, values.size() - first);
        p.record(fortran_record(edit_list, values.subspan(first, n)));
        if (first + n < values.size()) p.blank(slashes - 1);
    }
    p.blank(slashes);
}

// A 1973 array: the values padded with zeros to `size`, or to the next
// multiple of `per_line` when a modern case holds more.
std::vector<double> padded(const std::vector<double>& values, std::size_t size,
                           std::size_t per_line) {
    std::vector<double> out = values;
    std::size_t n = std::max(size, values.size());
    n = (n + per_line - 1) / per_line * per_line;
    out.resize(n, 0.0);
    return out;
}

// ---------------------------------------------------------------------------
// Initial-geometry page (SUBROUTINE BRIDLE, FORMATs 53-56)

constexpr std::array<std::string_view, 4> kGeometryValueRows{
    "8X,12(F8.3,2X)", "8X,12(F8.3,2X)", "8X,3(F9.0,1X),9(F8.3,2X)",
    "8X,8(F8.3,2X),4(F9.0,1X)",  // 10 values: stops before the third F9.0
};
constexpr std::array<std::size_t, 4> kGeometryRowSizes{12, 12, 12, 10};

void write_geometry_page(Printer& p, const Case& c, const InitialGeometryReport& geometry) {
    // FORMAT 53: (1H1,15X,20A4//)
    p.record("1" + std::string(15, ' ') + text_card(c.titles.condition));
    p.blank(2);
    // FORMAT 54: (1H ,10X,'INITIAL VALUES, ...')
    p.record(" " + std::string(10, ' ') +
             "INITIAL VALUES, ENGINEERING UNITS ARE METRIC (METERS, NEWTON, SEC)");
    // FORMAT 55: (1H ,/10X,'LH1',7X,... /10X,'LOP',...,'KH2'//)
    p.blank();
    std::size_t first = 0;
    for (const std::size_t n : kGeometryRowSizes) {
        std::vector<std::string_view> names;
        for (std::size_t i = first; i < first + n; ++i)
            names.push_back(kGeometryColumnTable[i].name);
        p.record(heading_record(' ', names));
        first += n;
    }
    p.blank(2);
    // FORMAT 56: the value list ends inside the last row, before its '//'.
    std::array<double, kGeometryColumnTable.size()> values{};
    for (std::size_t i = 0; i < values.size(); ++i)
        values[i] = geometry.*kGeometryColumnTable[i].field;
    first = 0;
    for (std::size_t row = 0; row < kGeometryRowSizes.size(); ++row) {
        const std::span<const double> row_values(values.data() + first, kGeometryRowSizes[row]);
        p.record(fortran_record(kGeometryValueRows[row], row_values));
        first += kGeometryRowSizes[row];
    }
}

// ---------------------------------------------------------------------------
// Input echo (main program, FORMATs 55, 56, 53, 58, 59, 60)

// FORMAT 56 (/10X,20A4) and FORMAT 53 (/10X,8F10.3/10X,8F10.3/).
void write_schedule(Printer& p, std::string_view title, const std::vector<double>& values) {
    p.blank();
    p.record(std::string(10, ' ') + text_card(title));
    p.blank();
    write_value_lines(p, "10X,8F10.3", padded(values, 16, 8), 8, 1);
}

// FORMAT 58 or 60 (1H ,10X,'...'//) and FORMAT 59 (1H ,10X,8(F10.1)//).
void write_spring_array(Printer& p, std::string_view title, const std::vector<double>& values) {
    p.record(" " + std::string(10, ' ') + std::string(title));
    p.blank(2);
    const std::vector<double> all = padded(values, 8, 8);
    for (std::size_t first = 0; first < all.size(); first += 8) {
        p.record(" " + fortran_record("10X,8(F10.1)", std::span(all).subspan(first, 8)));
        p.blank(2);
    }
}

void write_input_echo(Printer& p, const Case& c, EquationSet equations) {
    // FORMAT 55: (/10X,'SHUTTLE ROCKET MOTOR',5X,20A4). The 1973 program
    // printed its first vehicle's name for every case; the 1973 listing keeps
    // it so that it compares line by line with an archived one, the manual's
    // a neutral label in the same 20 columns (docs/deviations.md).
    std::string vehicle(listing_vehicle_label(equations));
    vehicle.resize(20, ' ');
    p.blank();
    p.record(std::string(10, ' ') + vehicle + std::string(5, ' ') + text_card(c.titles.atmosphere));
    write_schedule(p, c.titles.time_title, c.decelerator.inflation.time);
    write_schedule(p, c.titles.area_title, c.decelerator.inflation.area);
    write_spring_array(p, "SPRING CONSTANT ARRAY, KKS(8)", c.riser.spring_constant.y);
    write_spring_array(p, "SPRING CONSTANT TENSION ARRAY, TTENS(8)", c.riser.spring_constant.x);
}

// ---------------------------------------------------------------------------
// Aerodynamic parameters (main program, FORMATs 3-18)

constexpr std::size_t kMachRows = 8;       // AAM(8)
constexpr std::size_t kAlphaColumns = 16;  // AALP(16)

// A title record: 1H1 (new page) or 1H followed by 10X, or (FORMAT 18) a bare
// 10X whose first blank is the carriage control. Two empty records follow.
void write_title(Printer& p, char carriage_control, std::string_view title) {
    if (carriage_control == 0) {
        p.record(std::string(10, ' ') + std::string(title));
    } else {
        p.record(std::string(1, carriage_control) + std::string(10, ' ') + std::string(title));
    }
    p.blank(2);
}

// FORMAT 3 (2(1X,8F8.3//)): an angle array in degrees, 16 values.
void write_angle_array(Printer& p, const std::vector<double>& radians) {
    std::vector<double> degrees;
    for (double a : radians) degrees.push_back(a * (180.0 / std::numbers::pi));
    write_value_lines(p, "1X,8F8.3", padded(degrees, kAlphaColumns, 8), 8, 2);
}

// FORMAT 16 (1X,8F8.3//): a Mach array, 8 values.
void write_mach_array(Printer& p, const std::vector<double>& mach) {
    write_value_lines(p, "1X,8F8.3", padded(mach, kMachRows, 8), 8, 2);
}

// FORMAT 6 (16(1X,8F8.4//)): ((C(I,J),J=1,16),I=1,8), a Mach row on 2 lines.
void write_coefficient_array(Printer& p, const Table2D& table) {
    const std::size_t rows = std::max(kMachRows, table.mach.size());
    const std::size_t columns = std::max(kAlphaColumns, (table.alpha.size() + 7) / 8 * 8);
    std::vector<double> values(rows * columns, 0.0);
    const std::size_t n_alpha = table.alpha.size();
    for (std::size_t i = 0; i < table.mach.size(); ++i) {
        for (std::size_t j = 0; j < n_alpha; ++j) {
            const std::size_t k = i * n_alpha + j;
            if (k < table.values.size()) values[i * columns + j] = table.values[k];
        }
    }
    write_value_lines(p, "1X,8F8.4", values, 8, 2);
}

void write_aero_pages(Printer& p, const Case& c) {
    const AeroTables& fore = c.forebody.aero;
    const AeroTables& aft = c.decelerator.aero;
    write_title(p, '1', "AERODYNAMIC PARAMETERS");                         // FORMAT 17
    write_title(p, 0, "FORBODY ANGLE OF ATTACK ARRAY, AALP(16) DEGREES");  // FORMAT 18
    write_angle_array(p, fore.axial.alpha);
    write_title(p, ' ', "MACH NUMBER ARRAY, AAM(8)");  // FORMAT 4
    write_mach_array(p, fore.axial.mach);
    write_title(p, ' ', "FORBODY AXIAL COEF. ARRAY, CCA(8,16)");  // FORMAT 5
    write_coefficient_array(p, fore.axial);
    write_title(p, ' ', "FORBODY NORMAL COEF. ARRAY, CCN(8,16)");  // FORMAT 7
    write_coefficient_array(p, fore.normal);
    write_title(p, '1', "FORBODY PITCH MOM COEF. ARRAY, CCM(8,16)");  // FORMAT 8
    write_coefficient_array(p, fore.moment);
    write_title(p, ' ', "FORBODY PITCH DAMPING COEF. ARRAY, CCMQ(8,16)");  // FORMAT 9
    write_coefficient_array(p, fore.damping_moment);
    write_title(p, '1', "AFTBODY ANGLE OF ATTACK ARRAY, AALPP(16) DEGREE");  // FORMAT 10
    write_angle_array(p, aft.axial.alpha);
    write_title(p, ' ', "AFTBODY MACH NUMBER ARRAY,AAMP(8)");  // FORMAT 11
    write_mach_array(p, aft.axial.mach);
    write_title(p, ' ', "AFTBODY AXIAL COEF. ARRAY, CCAP(8,16)");  // FORMAT 12
    write_coefficient_array(p, aft.axial);
    write_title(p, ' ', "AFTBODY NORMAL COEF. ARRAY, CCNP(8,16)");  // FORMAT 13
    write_coefficient_array(p, aft.normal);
    write_title(p, '1', "AFTBODY PITCH MOM COEF. ARRAY,CCMP(8,16)");  // FORMAT 14
    write_coefficient_array(p, aft.moment);
    write_title(p, ' ', "AFTBODY PITCH DAMPING COEF. ARRAY, CCMQP(8,16)");  // FORMAT 15
    write_coefficient_array(p, aft.damping_moment);
}

// ---------------------------------------------------------------------------
// Output blocks (main program, FORMATs 50, 51, 52; SUBR FORMAT 50)

// FORMAT 50, with the headings as the manual's sample page prints them.
constexpr std::array<std::array<std::string_view, 12>, 7> kBlockHeadings{{
    {"TIME", "RANGE", "HORVEL", "HORACC", "TOTACC", "GAMMA", "MACH NO", "TENSION", "PHI", "QX",
     "CA", "CAP"},
    {"TORQUE", "ALTITUDE", "VERTVEL", "VERTACC", "TOTACCP", "GAMMAP", "MACH NOP", "DAMPING", "PHID",
     "QZ", "CN", "CNP"},
    {"MASS", "THETA", "THEVEL", "THEACC", "AX-G", "ALPHA", "DY-PR", "LTO", "MU", "QTHE", "CM",
     "CMP"},
    {"MASSP", "RANGEP", "HORVELP", "HORACCP", "NOR-G", "ALPHAP", "DY-PRP", "LT", "MUD", "QXP",
     "CMQ", "CMQP"},
    {"IY", "ALTITUDEP", "VERTVELP", "VERTACCP", "AX-GP", "VELOCITY", "DP", "LTD", "CHI", "QZP", "K",
     "CAAP"},
    {"IYP", "THETAP", "THEVELP", "THEACCP", "NOR-GP", "VELOCITYP", "DENSITY", "DCG", "CHID",
     "QTHEP", "C", "SP"},
    {"LAMDA", "A", "B", "PHI1", "PHI2", "ABAR", "BBAR", "NUP", "APBAR", "BPBAR", "LOP", "GUST VEL"},
}};

// FORMAT 51, one edit list per printed row.
constexpr std::array<std::string_view, 7> kBlockRows{
    "8X,F8.3,1X,8(F9.1,1X),F9.0,2X,2(F8.5,2X)",
    "8X,9(F8.1,2X),F9.0,1X,2(F8.4,2X)",
    "8X,F8.2,2X,8(F8.2,2X),F10.0,2(F8.4,2X)",
    "8X,F9.3,2X,8(F8.2,2X),F9.0,1X,2(F8.4,2X)",
    "7X,F9.0,2X,8(F8.1,2X),F9.0,1X,F9.0,1X,F8.1",
    "8X,6(F9.2,1X),E10.4,2(F8.2,2X),F9.0,1X,2(F9.2,2X)",
    "8X,12(F8.2,2X)",
};

constexpr int kBlocksPerPage = 6;  // the main program's JJJ counter

// FORMAT 50: (1H1,9X,'TIME',... /10X,'TORQUE',... ///)
void write_block_heading(Printer& p) {
    for (std::size_t row = 0; row < kBlockHeadings.size(); ++row) {
        p.record(heading_record(row == 0 ? '1' : ' ', kBlockHeadings[row]));
    }
    p.blank(3);
}

// FORMAT 51's rows, read once: a listing writes thousands of blocks.
const std::vector<FortranEditList>& block_row_lists() {
    static const std::vector<FortranEditList> lists(kBlockRows.begin(), kBlockRows.end());
    return lists;
}

// FORMAT 51: 7 rows of 12, then an empty record (its final '/').
void write_block(Printer& p, const PrintRecord& block) {
    std::array<double, kPrintColumns> values{};
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = block.*kPrintColumnTable[i].field;
    std::string record;
    record.reserve(160);
    for (std::size_t row = 0; row < kBlockRows.size(); ++row) {
        record.clear();
        block_row_lists()[row].append(record, std::span(values).subspan(row * 12, 12));
        p.record(record);
    }
    p.blank();
}

// FORMAT 52: (///20X,'RUN ENDED BY CONSTRAINT'///)
void write_run_end(Printer& p) {
    p.blank(3);
    p.record(std::string(20, ' ') + "RUN ENDED BY CONSTRAINT");
    p.blank(3);
}

void write_diagnostic(Printer& p, const Diagnostic& d) {
    if (d.code == "bridle-not-converged") {
        // SUBR's FORMAT 50: (20X,'ITERATION DOES NOT CONVERGE')
        p.record(std::string(20, ' ') + "ITERATION DOES NOT CONVERGE");
        char time[64];
        std::snprintf(time, sizeof time, "  (T = %.6g s)", d.time);
        p.line(time);
        return;
    }
    const bool fatal = d.severity == Diagnostic::Severity::fatal;
    p.line(std::string(fatal ? "  FATAL: " : "  WARNING: ") + d.message);
}

// "  EVENT at T = 2.12457 s: riser-slack: riser slack (LT < LT0)", with
// "(to one step)" when a fixed step only bracketed it.
void write_event(Printer& p, const Event& e) {
    char time[64];
    std::snprintf(time, sizeof time, "%.9g", e.time);
    p.line(std::string("  EVENT at T = ") + time + " s: " + std::string(event_kind_name(e.kind)) +
           ": " + e.description + (e.located ? "" : " (to one step)"));
}

// The blocks in the order the main program prints them, each diagnostic
// after the `blocks_before`-th block (those with 0 after the first heading,
// which the 1973 program writes before its first call of SUBR), each event
// after the last block printed at or before its time.
void write_blocks(Printer& p, const RunResult& result) {
    struct Note {
        long blocks_before;
        double time;
        const Diagnostic* diagnostic;
        const Event* event;
    };
    std::vector<Note> pending;
    for (const Diagnostic& d : result.diagnostics)
        pending.push_back({d.blocks_before, d.time, &d, nullptr});
    for (const Event& e : result.events) {
        const auto after =
            std::upper_bound(result.blocks.begin(), result.blocks.end(), e.time,
                             [](double t, const PrintRecord& block) { return t < block.time; });
        pending.push_back({static_cast<long>(after - result.blocks.begin()), e.time, nullptr, &e});
    }
    std::stable_sort(pending.begin(), pending.end(), [](const Note& a, const Note& b) {
        return a.blocks_before != b.blocks_before ? a.blocks_before < b.blocks_before
                                                  : a.time < b.time;
    });
    std::size_t next = 0;
    const auto write_note = [&](const Note& n) {
        if (n.diagnostic) {
            write_diagnostic(p, *n.diagnostic);
        } else {
            write_event(p, *n.event);
        }
    };
    const auto write_diagnostics_up_to = [&](long printed) {
        while (next < pending.size() && pending[next].blocks_before <= printed) {
            write_note(pending[next++]);
        }
    };

    write_block_heading(p);
    write_diagnostics_up_to(0);
    int on_page = 0;  // regular blocks under the current heading
    for (std::size_t i = 0; i < result.blocks.size(); ++i) {
        if (static_cast<long>(i) == result.final_block) {
            // Not counted by JJJ: it follows the message on the same page.
            write_run_end(p);
        } else {
            if (on_page == kBlocksPerPage) {
                write_block_heading(p);
                on_page = 0;
            }
            ++on_page;
        }
        write_block(p, result.blocks[i]);
        write_diagnostics_up_to(static_cast<long>(i) + 1);
    }
    while (next < pending.size()) write_note(pending[next++]);
}

}  // namespace

std::string_view listing_vehicle_label(EquationSet equations) {
    return equations == EquationSet::listing_1973 ? "SHUTTLE ROCKET MOTOR" : "ATMOSPHERE";
}

void write_listing(std::ostream& out, const Case& c, const RunResult& result,
                   EquationSet equations) {
    Printer p(out);
    write_geometry_page(p, c, result.geometry);
    write_input_echo(p, c, equations);
    write_aero_pages(p, c);
    write_blocks(p, result);
}

ListingRecorder::ListingRecorder(const Model& model, std::ostream& out)
    : model_(model), out_(out) {}

void ListingRecorder::begin(const RunResult& live) {
    live_ = &live;
    Printer p(out_);
    write_geometry_page(p, model_.input, live.geometry);
    write_input_echo(p, model_.input, model_.options.equations);
    write_aero_pages(p, model_.input);
    write_block_heading(p);
}

// The diagnostics and events the run added since the last look: a
// diagnostic knows its place (blocks_before), an event waits for the first
// block after its time.
void ListingRecorder::collect(const RunResult& r) {
    for (; diagnostics_seen_ < r.diagnostics.size(); ++diagnostics_seen_) {
        const Diagnostic& d = r.diagnostics[diagnostics_seen_];
        pending_.push_back({d.blocks_before, d.time, diagnostics_seen_, d});
    }
    for (; events_seen_ < r.events.size(); ++events_seen_) {
        const Event& e = r.events[events_seen_];
        pending_.push_back({-1, e.time, events_seen_, e});
    }
}

// Events before `before_time` (the next block's) follow the blocks written:
// the drivers add each event before the first block after its time.
void ListingRecorder::place_events(double before_time) {
    for (Note& n : pending_)
        if (n.blocks_before < 0 && n.time < before_time) n.blocks_before = written_;
}

// The notes placed after at most `printed` blocks, in write_listing's order.
void ListingRecorder::write_notes_up_to(long printed) {
    const auto placed = [printed](const Note& n) {
        return n.blocks_before >= 0 && n.blocks_before <= printed;
    };
    std::vector<Note> ready;
    std::vector<Note> rest;
    for (Note& n : pending_) (placed(n) ? ready : rest).push_back(std::move(n));
    pending_ = std::move(rest);
    std::sort(ready.begin(), ready.end(), [](const Note& a, const Note& b) {
        if (a.blocks_before != b.blocks_before) return a.blocks_before < b.blocks_before;
        if (a.time != b.time) return a.time < b.time;
        if (a.what.index() != b.what.index()) return a.what.index() < b.what.index();
        return a.index < b.index;
    });
    Printer p(out_);
    for (const Note& n : ready) {
        if (const auto* d = std::get_if<Diagnostic>(&n.what)) {
            write_diagnostic(p, *d);
        } else {
            write_event(p, std::get<Event>(n.what));
        }
    }
}

void ListingRecorder::row(double t, const State& s, const Evaluation& e, bool final) {
    if (live_) collect(*live_);
    place_events(t);
    write_notes_up_to(written_);
    Printer p(out_);
    if (final) {
        // Not counted by JJJ: it follows the message on the same page.
        write_run_end(p);
    } else {
        if (on_page_ == kBlocksPerPage) {
            write_block_heading(p);
            on_page_ = 0;
        }
        ++on_page_;
    }
    write_block(p, build_print_record(model_, t, s, e));
    ++written_;
}

void ListingRecorder::end(const RunResult& result) {
    if (!live_) begin(result);  // a run that never began (none in the drivers)
    live_ = nullptr;            // the run's own result may be gone: `result` holds it all
    collect(result);
    place_events(std::numeric_limits<double>::infinity());
    write_notes_up_to(std::numeric_limits<long>::max());
}

}  // namespace paraload
