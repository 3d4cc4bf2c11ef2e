#include "paraload/study/report_writers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "paraload/io/output/plots.hpp"

namespace paraload::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Shortest text that reads back to the same double.
std::string shortest(double v) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, ec == std::errc{} ? end : buffer);
}

// A value for people: 6 significant digits; "n/a" for NaN.
std::string shown(double v) {
    if (std::isnan(v)) return "n/a";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

json number(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}
json number(const std::optional<double>& v) {
    return v ? number(*v) : json(nullptr);
}

// "P99.865" for 0.99865.
std::string percentile_name(double p) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "P%.10g", p * 100);
    return buffer;
}

// A gnuplot single-quoted string: nothing inside is interpreted but the
// quote itself, written twice; a line break (which would end the command)
// becomes a space. Every text that comes from a study goes through this.
std::string gp_quote(std::string_view s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'')
            out += "''";
        else if (c == '\n' || c == '\r')
            out += ' ';
        else
            out += c;
    }
    return out + "'";
}

// A file name from an output's name: letters, digits, '_', '-', '.' kept.
std::string file_safe(std::string_view name) {
    std::string out;
    for (char c : name)
        out += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')
                   ? c
                   : '_';
    return out.empty() ? "output" : out;
}

std::string stem_of(std::size_t j, const std::string& name) {
    char prefix[16];
    std::snprintf(prefix, sizeof prefix, "%02zu_", j + 1);
    return prefix + file_safe(name);
}

bool any_finite(const std::vector<double>& v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

void write_file(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw ReportWriteError("cannot write " + path.string());
}

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// gnuplot's SVG as an element to inline: the XML declaration and DOCTYPE
// dropped, its ids (and the references to them) prefixed so that the
// figures of one page do not share ids.
std::string inline_svg(const std::string& svg, const std::string& prefix) {
    const auto start = svg.find("<svg");
    if (start == std::string::npos) return std::string();
    std::string s = svg.substr(start);
    const auto replace_all = [&](const std::string& from, const std::string& to) {
        for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
            s.replace(at, from.size(), to);
    };
    for (const char* q : {"'", "\""}) {
        replace_all(std::string("id=") + q, std::string("id=") + q + prefix);
        replace_all(std::string("href=") + q + "#", std::string("href=") + q + "#" + prefix);
        replace_all(std::string("url(#"), std::string("url(#") + prefix);
    }
    return s;
}

}  // namespace

std::string html_escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&#39;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

json report_json(const StudyReport& r) {
    json j;
    j["source"] = r.source;
    j["study"] = {{"seed", r.info.seed},          {"case_count", r.info.case_count},
                  {"sampling", r.info.sampling},  {"version", r.info.version},
                  {"shard", r.info.shard},        {"options", r.info.options},
                  {"inputs", r.info.inputs},      {"outputs", r.info.outputs},
                  {"case_text", r.info.case_text}};
    j["cases"] = {
        {"rows", r.case_rows},
        {"ok", r.ok_cases},
        {"failed", r.failed_cases},
        {"numerical_failure", r.numerical_failures},
        {"missing", r.info.case_count > r.case_rows ? r.info.case_count - r.case_rows : 0}};
    j["confidence"] = r.options.confidence;
    j["requirement"] = {{"percentile", r.requirement.percentile},
                        {"confidence", r.requirement.confidence},
                        {"cases_needed", r.requirement.cases_needed},
                        {"cases_available", r.requirement.cases_available},
                        {"enough", r.requirement.enough}};
    json outputs = json::array();
    for (const OutputReport& o : r.outputs) {
        json out;
        out["name"] = o.name;
        out["count"] = o.summary.count;
        out["mean"] = number(o.summary.mean);
        out["sigma"] = number(o.summary.sigma);
        out["min"] = number(o.summary.min);
        out["max"] = number(o.summary.max);
        json ps = json::array();
        for (const PercentileEstimate& e : o.percentiles)
            ps.push_back({{"p", e.p},
                          {"name", percentile_name(e.p)},
                          {"value", number(e.value)},
                          {"confidence", e.confidence},
                          {"lower_bound", number(e.lower)},
                          {"upper_bound", number(e.upper)},
                          {"cases_needed", e.cases_needed},
                          {"enough", o.summary.count >= e.cases_needed}});
        out["percentiles"] = std::move(ps);
        json sens = json::object();
        for (std::size_t i = 0; i < o.spearman.size() && i < r.info.inputs.size(); ++i)
            sens[r.info.inputs[i]] = number(o.spearman[i]);
        out["spearman"] = std::move(sens);
        json hist = json::array();
        for (const HistogramBin& b : o.histogram)
            hist.push_back({{"lower", b.lower}, {"upper", b.upper}, {"count", b.count}});
        out["histogram"] = std::move(hist);
        outputs.push_back(std::move(out));
    }
    j["outputs"] = std::move(outputs);
    j["worst_output"] = r.worst_output;
    json worst = json::array();
    for (const WorstCase& w : r.worst) {
        json in = json::object();
        for (std::size_t i = 0; i < w.inputs.size() && i < r.info.inputs.size(); ++i)
            in[r.info.inputs[i]] = number(w.inputs[i]);
        worst.push_back({{"case_index", w.case_index}, {"value", number(w.value)}, {"inputs", in}});
    }
    j["worst_cases"] = std::move(worst);
    json failed = json::array();
    for (const FailedCase& f : r.failed) {
        json in = json::object();
        for (std::size_t i = 0; i < f.inputs.size() && i < r.info.inputs.size(); ++i)
            in[r.info.inputs[i]] = number(f.inputs[i]);
        failed.push_back({{"case_index", f.case_index},
                          {"status", std::string(status_name(f.status))},
                          {"message", f.message},
                          {"inputs", in}});
    }
    j["failed_cases"] = std::move(failed);
    j["failed_cases_listed"] = r.failed.size();
    return j;
}

std::vector<ReportFigure> report_figures(const StudyReport& r) {
    std::vector<ReportFigure> figures;
    for (std::size_t j = 0; j < r.outputs.size(); ++j) {
        const OutputReport& o = r.outputs[j];
        if (o.summary.count == 0) continue;
        const std::string stem = stem_of(j, o.name);
        figures.push_back({j, "histogram", stem + "_histogram",
                           "Histogram of " + o.name + " with the percentiles marked"});
        figures.push_back({j, "cdf", stem + "_cdf",
                           "Empirical CDF of " + o.name + " with the percentiles marked"});
        if (any_finite(o.spearman))
            figures.push_back(
                {j, "tornado", stem + "_tornado",
                 "Sensitivity of " + o.name + " to each input: Spearman rank correlation"});
    }
    return figures;
}

std::string figure_script(const StudyReport& r, std::size_t j) {
    const OutputReport& o = r.outputs[j];
    const std::string stem = stem_of(j, o.name);
    std::string s;
    s += "# paraload report: the figures of output " + std::to_string(j + 1) +
         ". Rerun from this folder to restyle: gnuplot " + stem + ".gp\n";
    s += "set encoding utf8\n";
    s += "name = " + gp_quote(o.name) + "\n";
    s += "$hist << EOD\n";
    for (const HistogramBin& b : o.histogram) {
        const double width =
            b.upper > b.lower ? b.upper - b.lower : std::max(std::abs(b.lower) * 1e-3, 1e-12);
        s += shortest(0.5 * (b.lower + b.upper)) + " " + std::to_string(b.count) + " " +
             shortest(width) + "\n";
    }
    s += "EOD\n$cdf << EOD\n";
    for (const CdfPoint& c : o.cdf) s += shortest(c.value) + " " + shortest(c.probability) + "\n";
    s += "EOD\n";
    // The percentiles as vertical lines with their names at the top.
    std::string marks;
    int tag = 10;
    for (const PercentileEstimate& e : o.percentiles) {
        if (!std::isfinite(e.value)) continue;
        marks += "  set arrow " + std::to_string(tag) + " from " + shortest(e.value) +
                 ", graph 0 to " + shortest(e.value) +
                 ", graph 1 nohead dashtype 2 linewidth 1.5 linecolor rgb '#c00000' front\n";
        marks += "  set label " + std::to_string(tag) + " " + gp_quote(percentile_name(e.p)) +
                 " at " + shortest(e.value) + ", graph " + shortest(0.97 - 0.06 * (tag - 10)) +
                 " right offset character -0.4, 0 textcolor rgb '#c00000' front\n";
        ++tag;
    }
    const double lo = o.summary.min, hi = o.summary.max;
    const double pad = hi > lo ? 0.03 * (hi - lo) : std::max(std::abs(lo) * 0.01, 1e-9);
    const std::string xrange =
        "  set xrange [" + shortest(lo - pad) + ":" + shortest(hi + pad) + "]\n";

    // The tornado: inputs by |rho|, the largest at the top.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < o.spearman.size(); ++i)
        if (std::isfinite(o.spearman[i])) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::abs(o.spearman[a]) < std::abs(o.spearman[b]);
    });
    const int tornado_height = 160 + 34 * static_cast<int>(order.size());

    const auto terminal = [&](const std::string& kind, int width, int height) {
        std::string t;
        t += "  if (format eq 'svg') {\n";
        t += "    set terminal svg size " + std::to_string(width) + "," + std::to_string(height) +
             " noenhanced font 'Helvetica,14' background rgb 'white'\n";
        t += "  } else {\n";
        t += "    set terminal pngcairo size " + std::to_string(width) + "," +
             std::to_string(height) + " noenhanced font 'Helvetica,12' background rgb 'white'\n";
        t += "  }\n";
        t += "  set output '" + stem + "_" + kind + ".' . format\n";
        return t;
    };

    if (!order.empty()) {
        s += "$rho << EOD\n";
        for (std::size_t k = 0; k < order.size(); ++k)
            s += std::to_string(k + 1) + " " + shortest(o.spearman[order[k]]) + "\n";
        s += "EOD\n";
    }
    s += "do for [format in 'svg png'] {\n";
    // Histogram.
    s += "  reset\n" + terminal("histogram", 640, 440);
    s += "  set title 'Histogram of ' . name\n  set xlabel name\n  set ylabel 'cases'\n";
    s += "  set grid\n  set key off\n  set yrange [0:*]\n  set offsets 0, 0, graph 0.35, 0\n";
    s += "  set style fill solid 0.6 border rgb '#1f4e9c'\n" + xrange + marks;
    s += "  plot $hist using 1:2:3 with boxes linecolor rgb '#6d8fd0'\n  set output\n";
    // Empirical CDF.
    s += "  reset\n" + terminal("cdf", 640, 440);
    s += "  set title 'Empirical CDF of ' . name\n  set xlabel name\n";
    s += "  set ylabel 'fraction of cases'\n  set grid\n  set key off\n";
    s += "  set yrange [0:1.05]\n" + xrange + marks;
    s += "  plot $cdf using 1:2 with steps linewidth 2 linecolor rgb '#1f4e9c'\n  set output\n";
    // Tornado.
    if (!order.empty()) {
        s += "  reset\n" + terminal("tornado", 900, tornado_height);
        s += "  set title 'Sensitivity of ' . name . ': Spearman rank correlation'\n";
        s += "  set xrange [-1.25:1.25]\n  set xtics -1, 0.5, 1\n  set yrange [0.3:" +
             std::to_string(order.size()) +
             ".7]\n  set grid xtics\n  set key off\n  set xzeroaxis linewidth 1.5\n";
        s += "  set xlabel 'rank correlation with ' . name\n  set lmargin 34\n";
        s += "  set ytics (";
        for (std::size_t k = 0; k < order.size(); ++k)
            s += (k ? ", " : "") + gp_quote(r.info.inputs[order[k]]) + " " + std::to_string(k + 1);
        s += ")\n  set style fill solid 0.8 noborder\n";
        s += "  plot $rho using (0):1:($2 < 0 ? $2 : 0):($2 < 0 ? 0 : $2):($1 - 0.35):($1 + 0.35):"
             "($2 < 0 ? 0xc00000 : 0x1f4e9c) with boxxyerror linecolor rgb variable, \\\n"
             "       $rho using ($2 < 0 ? $2 : NaN):1:(sprintf('%+.3f', $2)) with labels "
             "right offset character -0.5, 0, \\\n"
             "       $rho using ($2 < 0 ? NaN : $2):1:(sprintf('%+.3f', $2)) with labels "
             "left offset character 0.5, 0\n";
        s += "  set output\n";
    }
    s += "}\n";
    return s;
}

std::string report_html(const StudyReport& r, const std::vector<ReportFigure>& figures,
                        const std::vector<std::string>& svgs) {
    const auto e = [](std::string_view t) { return html_escape(t); };
    std::string h;
    const std::string title = "Dispersion study report: " + fs::path(r.source).filename().string();
    h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    h += "<title>" + e(title) + "</title>\n<style>\n";
    h += "body{font-family:Helvetica,Arial,sans-serif;max-width:1100px;margin:2em auto;"
         "padding:0 1em;color:#222;line-height:1.4}\n"
         "h1{font-size:1.6em;border-bottom:2px solid #1f4e9c}h2{color:#1f4e9c;margin-top:2em}\n"
         "table{border-collapse:collapse;margin:0.5em 0 1em}"
         "th,td{border:1px solid #bbb;padding:0.25em 0.6em;text-align:right}"
         "th{background:#e8eef8}td.t,th.t{text-align:left}\n"
         ".wide{overflow-x:auto}.ok{color:#17692b;font-weight:bold}"
         ".bad{color:#c00000;font-weight:bold}\n"
         "pre{background:#f5f5f5;padding:0.8em;overflow-x:auto;font-size:0.85em}\n"
         ".figs{display:flex;flex-wrap:wrap;gap:0 1.5em}.figs figure{flex:1 1 480px;margin:1em 0}"
         "figure svg{max-width:100%;height:auto}"
         "figcaption{font-size:0.9em;color:#555}\n"
         "details{margin:0.5em 0}summary{cursor:pointer;color:#1f4e9c}\n";
    h += "</style>\n</head>\n<body>\n";
    h += "<h1>" + e(title) + "</h1>\n";

    // The study.
    h += "<h2>Study</h2>\n<table>\n";
    const auto row = [&](const std::string& k, const std::string& v) {
        h += "<tr><th class=\"t\">" + e(k) + "</th><td class=\"t\">" + e(v) + "</td></tr>\n";
    };
    row("Database", r.source);
    row("paraload version", r.info.version);
    row("Seed", std::to_string(r.info.seed));
    row("Cases (N)", std::to_string(r.info.case_count));
    row("Sampling", r.info.sampling == "lhs"  ? "Latin hypercube (lhs)"
                    : r.info.sampling == "mc" ? "Monte Carlo (mc)"
                                              : r.info.sampling);
    if (!r.info.shard.empty()) row("Shard", r.info.shard);
    row("Rows in the database", std::to_string(r.case_rows));
    row("Cases ok", std::to_string(r.ok_cases));
    row("Cases failed", std::to_string(r.failed_cases));
    row("Numerical failures", std::to_string(r.numerical_failures));
    std::string inputs;
    for (std::size_t i = 0; i < r.info.inputs.size(); ++i)
        inputs += (i ? ", " : "") + r.info.inputs[i];
    row("Dispersed inputs", inputs.empty() ? "none" : inputs);
    h += "</table>\n";
    if (r.case_rows < r.info.case_count)
        h += "<p class=\"bad\">" + std::to_string(r.info.case_count - r.case_rows) +
             " of the study's cases have no row yet: the study is incomplete.</p>\n";
    if (!r.info.options.empty())
        h += "<details><summary>Options</summary><pre>" + e(r.info.options) + "</pre></details>\n";
    h += "<details><summary>Case file</summary><pre>" + e(r.info.case_text) + "</pre></details>\n";

    // The requirement.
    char pct[32];
    std::snprintf(pct, sizeof pct, "%.10g", r.requirement.percentile * 100);
    char conf[32];
    std::snprintf(conf, sizeof conf, "%.10g", r.requirement.confidence * 100);
    h += "<h2>Cases needed</h2>\n<p>A distribution-free upper bound on the " + std::string(pct) +
         "th percentile at " + conf + " % confidence needs at least " +
         std::to_string(r.requirement.cases_needed) + " cases with the output; this study has " +
         std::to_string(r.requirement.cases_available) + " (the fewest of any output): ";
    h += r.requirement.enough ? "<span class=\"ok\">enough</span>.</p>\n"
                              : "<span class=\"bad\">not enough</span>.</p>\n";

    // Every output at a glance, linked to its section.
    h += "<h2>Summary</h2>\n<div class=\"wide\"><table>\n<tr><th class=\"t\">output</th>"
         "<th>count</th><th>mean</th><th>σ</th><th>max</th>";
    const std::size_t design = r.options.percentiles.empty() ? 0 : r.options.percentiles.size() - 1;
    const std::string design_name = r.options.percentiles.empty()
                                        ? std::string()
                                        : percentile_name(r.options.percentiles[design]);
    if (!design_name.empty())
        h += "<th>" + design_name + "</th><th>" + design_name + " upper bound</th>";
    h += "</tr>\n";
    for (std::size_t j = 0; j < r.outputs.size(); ++j) {
        const OutputReport& o = r.outputs[j];
        h += "<tr><td class=\"t\"><a href=\"#output-" + std::to_string(j + 1) + "\">" + e(o.name) +
             "</a></td><td>" + std::to_string(o.summary.count) + "</td><td>" +
             shown(o.summary.mean) + "</td><td>" + shown(o.summary.sigma) + "</td><td>" +
             shown(o.summary.max) + "</td>";
        if (!design_name.empty() && design < o.percentiles.size()) {
            const PercentileEstimate& p = o.percentiles[design];
            h += "<td>" + shown(p.value) + "</td><td>" + (p.upper ? shown(*p.upper) : "n/a") +
                 "</td>";
        }
        h += "</tr>\n";
    }
    h += "</table></div>\n";

    // The outputs.
    h += "<h2>Outputs</h2>\n<p>Bounds are one-sided, distribution-free, from order statistics at " +
         std::string(conf) + " % confidence each; n/a: too few cases for a bound.</p>\n";
    for (std::size_t j = 0; j < r.outputs.size(); ++j) {
        const OutputReport& o = r.outputs[j];
        h += "<h3 id=\"output-" + std::to_string(j + 1) + "\">" + e(o.name) + "</h3>\n";
        h += "<table>\n<tr><th>count</th><th>mean</th><th>σ</th><th>min</th><th>max</th></tr>\n";
        h += "<tr><td>" + std::to_string(o.summary.count) + "</td><td>" + shown(o.summary.mean) +
             "</td><td>" + shown(o.summary.sigma) + "</td><td>" + shown(o.summary.min) +
             "</td><td>" + shown(o.summary.max) + "</td></tr>\n</table>\n";
        h += "<table>\n<tr><th class=\"t\">percentile</th><th>value</th><th>lower bound</th>"
             "<th>upper bound</th><th>cases needed<br>for the upper bound</th></tr>\n";
        for (const PercentileEstimate& p : o.percentiles) {
            const bool enough = o.summary.count >= p.cases_needed;
            h += "<tr><td class=\"t\">" + percentile_name(p.p) + "</td><td>" + shown(p.value) +
                 "</td><td>" + (p.lower ? shown(*p.lower) : "n/a") + "</td><td>" +
                 (p.upper ? shown(*p.upper) : "n/a") + "</td><td class=\"" +
                 (enough ? "ok" : "bad") + "\">" + std::to_string(p.cases_needed) + "</td></tr>\n";
        }
        h += "</table>\n";
        h += "<div class=\"figs\">\n";
        for (std::size_t f = 0; f < figures.size(); ++f) {
            if (figures[f].output != j) continue;
            h += "<figure>\n" + (f < svgs.size() ? svgs[f] : std::string()) + "\n<figcaption>" +
                 e(figures[f].caption) + " (figures/" + e(figures[f].stem) +
                 ".png)</figcaption>\n</figure>\n";
        }
        h += "</div>\n";
        if (!r.info.inputs.empty()) {
            h += "<details><summary>Spearman rank correlations</summary>\n<table>\n"
                 "<tr><th class=\"t\">input</th><th>ρ</th></tr>\n";
            for (std::size_t i = 0; i < o.spearman.size() && i < r.info.inputs.size(); ++i)
                h += "<tr><td class=\"t\">" + e(r.info.inputs[i]) + "</td><td>" +
                     shown(o.spearman[i]) + "</td></tr>\n";
            h += "</table>\n</details>\n";
        }
    }

    // The worst cases.
    h += "<h2>Worst cases</h2>\n";
    if (r.worst.empty()) {
        h += "<p>No case has a value of the output.</p>\n";
    } else {
        h +=
            "<p>The " + std::to_string(r.worst.size()) + " largest values of " + e(r.worst_output) +
            ", with the drawn inputs (SI units or factors). Write one as a case file with "
            "<code>paraload rerun</code>.</p>\n<div class=\"wide\"><table>\n<tr><th>case</th><th>" +
            e(r.worst_output) + "</th>";
        for (const std::string& in : r.info.inputs) h += "<th>" + e(in) + "</th>";
        h += "</tr>\n";
        for (const WorstCase& w : r.worst) {
            h += "<tr><td>" + std::to_string(w.case_index) + "</td><td>" + shown(w.value) + "</td>";
            for (double v : w.inputs) h += "<td>" + shown(v) + "</td>";
            h += "</tr>\n";
        }
        h += "</table></div>\n";
    }

    // The failed cases.
    const std::uint64_t failures = r.failed_cases + r.numerical_failures;
    h += "<h2>Failed cases</h2>\n";
    if (failures == 0) {
        h += "<p>None.</p>\n";
    } else {
        h += "<p>" + std::to_string(failures) + " cases failed";
        if (r.failed.size() < failures)
            h += "; the first " + std::to_string(r.failed.size()) + " are listed";
        h += ".</p>\n<div class=\"wide\"><table>\n<tr><th>case</th><th class=\"t\">status</th>"
             "<th class=\"t\">message</th></tr>\n";
        for (const FailedCase& f : r.failed)
            h += "<tr><td>" + std::to_string(f.case_index) + "</td><td class=\"t\">" +
                 e(status_name(f.status)) + "</td><td class=\"t\">" + e(f.message) + "</td></tr>\n";
        h += "</table></div>\n";
    }
    h += "</body>\n</html>\n";
    return h;
}

std::vector<std::string> write_report(const StudyReport& r, const fs::path& dir,
                                      const std::string& gnuplot) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw ReportWriteError("cannot create the report folder " + dir.string() +
                               (ec ? ": " + ec.message() : ": not a folder"));
    const fs::path scratch = dir / (".report-" + std::to_string(::getpid()) + ".tmp");
    fs::remove_all(scratch, ec);
    fs::create_directories(scratch / "figures", ec);
    if (ec)
        throw ReportWriteError("cannot write into the report folder " + dir.string() + ": " +
                               ec.message());
    try {
        const std::vector<ReportFigure> figures = report_figures(r);
        const fs::path fig_dir = scratch / "figures";
        for (std::size_t j = 0; j < r.outputs.size(); ++j) {
            if (r.outputs[j].summary.count == 0) continue;
            const std::string script = stem_of(j, r.outputs[j].name) + ".gp";
            write_file(fig_dir / script, figure_script(r, j));
            try {
                run_gnuplot(gnuplot, fig_dir, script);  // io/output/plots.hpp: no shell
            } catch (const PlotError& e) {
                throw ReportWriteError(e.what());
            }
        }
        std::vector<std::string> svgs;
        for (std::size_t f = 0; f < figures.size(); ++f) {
            for (const char* ext : {".svg", ".png"}) {
                const fs::path image = fig_dir / (figures[f].stem + ext);
                if (!fs::exists(image) || fs::file_size(image) == 0)
                    throw ReportWriteError("gnuplot did not write " + image.string());
            }
            svgs.push_back(inline_svg(read_file(fig_dir / (figures[f].stem + ".svg")),
                                      "f" + std::to_string(f + 1) + "_"));
        }
        write_file(scratch / "report.json", report_json(r).dump(2) + "\n");
        write_file(scratch / "report.html", report_html(r, figures, svgs));

        // Into place: the figures first, the page last.
        std::vector<std::string> written;
        fs::remove_all(dir / "figures", ec);
        fs::rename(fig_dir, dir / "figures", ec);
        if (ec)
            throw ReportWriteError("cannot move the figures into " + dir.string() + ": " +
                                   ec.message());
        for (const auto& entry : fs::directory_iterator(dir / "figures"))
            written.push_back(entry.path().string());
        std::sort(written.begin(), written.end());
        for (const char* name : {"report.json", "report.html"}) {
            fs::rename(scratch / name, dir / name, ec);
            if (ec)
                throw ReportWriteError("cannot write " + (dir / name).string() + ": " +
                                       ec.message());
            written.push_back((dir / name).string());
        }
        fs::remove_all(scratch, ec);
        return written;
    } catch (...) {
        fs::remove_all(scratch, ec);
        throw;
    }
}

}  // namespace paraload::study
