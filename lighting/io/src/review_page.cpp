// The review page (review_page.hpp): plain HTML written as text, one section per cue.
#include "previs/io/review_page.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "previs/core/image.hpp"

namespace previs::io {

namespace {

// Seconds and degrees as a person writes them: 3, 2.5, 0.125 (at most three decimals).
std::string decimal(double v, int decimals = 3) {
    char text[48];
    std::snprintf(text, sizeof text, "%.*f", decimals, v);
    std::string s = text;
    if (s.find('.') != std::string::npos) {
        s.erase(s.find_last_not_of('0') + 1);
        if (s.back() == '.') s.pop_back();
    }
    return s == "-0" ? "0" : s;
}

std::string seconds(double s) { return decimal(s) + "&nbsp;s"; }

// The filter colour as the display shows it (sRGB), for the swatch and its hex.
std::string hex_color(glm::vec3 linear) {
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", srgb_byte(linear.x), srgb_byte(linear.y), srgb_byte(linear.z));
    return text;
}

std::string slot_name(const Wheel* wheel, int slot) {
    if (!wheel) return {};
    if (slot < 0 || std::size_t(slot) >= wheel->slots.size()) return "slot " + std::to_string(slot);
    const std::string& name = wheel->slots[std::size_t(slot)].name;
    return name.empty() ? (slot == 0 ? "open" : "slot " + std::to_string(slot)) : name;
}

const char* kGroupNames[] = {"position", "colour", "beam", "intensity"};

std::string times_html(const Cue& cue) {
    std::string out = "<p class=\"times\"><span>fade " + seconds(cue.timing.fade_s) + "</span><span>delay " +
                      seconds(cue.timing.delay_s) + "</span><span>follow " +
                      (cue.follow_s ? seconds(*cue.follow_s) : std::string("&ndash;")) + "</span>";
    for (std::size_t g = 0; g < cue.group_timing.size(); ++g) {
        if (!cue.group_timing[g]) continue;
        out += "<span>" + std::string(kGroupNames[g]) + " fade " + seconds(cue.group_timing[g]->fade_s) + ", delay " +
               seconds(cue.group_timing[g]->delay_s) + "</span>";
    }
    return out + "</p>\n";
}

std::string gobo_html(const std::string& name, const GoboState& g) {
    if (name.empty()) return "&ndash;";
    std::string out = html_escape(name);
    // Appended piece by piece: GCC 12 at -O3 sees a false overlap in " " + temporary (-Wrestrict).
    if (g.slot != 0 && g.rotation_deg != 0.0f) out.append(" ").append(decimal(g.rotation_deg, 1)).append("&deg;");
    if (g.slot != 0 && g.spin_rpm != 0.0f) out += " spin " + decimal(g.spin_rpm, 1) + "&nbsp;rpm";
    if (g.slot != 0 && g.shake_hz != 0.0f) out += " shake " + decimal(g.shake_hz, 1) + "&nbsp;Hz";
    return out;
}

std::string fixture_row(const ReviewFixture& f) {
    const FixtureState& s = f.state;
    const auto percent = [](float level) { return decimal(std::round(level * 1000.0f) / 10.0f, 1) + "&nbsp;%"; };
    std::string dimmer = percent(s.dimmer);
    if (s.shutter == ShutterMode::closed) dimmer += " closed";
    if (s.shutter == ShutterMode::strobe) dimmer += " strobe " + decimal(s.strobe_hz, 1) + "&nbsp;Hz";
    if (f.hazer) dimmer = "haze " + percent(s.haze_output) + " fan " + percent(s.fan);
    const std::string hex = hex_color(s.color);
    std::string color = "<span class=\"swatch\" style=\"background:" + hex + "\"></span>" + hex;
    if (!f.color_slot.empty() && s.color_slot != 0) color.append(" ").append(html_escape(f.color_slot));
    std::string prism = f.prism.empty() || s.prism_slot == 0 ? std::string("&ndash;") : html_escape(f.prism);
    return std::string("<tr") + (f.from_cues ? "" : " class=\"show-look\"") + "><td>" + std::to_string(f.number) +
           "</td><td>" + html_escape(f.name) + "</td><td class=\"num\">" + dimmer + "</td><td class=\"num\">" +
           decimal(s.pan_deg, 1) + "&deg;</td><td class=\"num\">" + decimal(s.tilt_deg, 1) +
           "&deg;</td><td class=\"num\">" + decimal(s.zoom_deg, 1) + "&deg;</td><td>" + color + "</td><td>" +
           gobo_html(f.gobos[0], s.gobos[0]) + "</td><td>" + gobo_html(f.gobos[1], s.gobos[1]) + "</td><td>" + prism +
           "</td></tr>\n";
}

// The entry's anchor and heading: a cue's by its number, the show's look as such.
std::string entry_id(const ReviewCue& c) { return c.look ? "look" : "cue-" + c.cue.number.text(); }
std::string entry_name(const ReviewCue& c) { return c.look ? "the show's look" : "cue " + c.cue.number.text(); }

constexpr const char* kStyle = R"(
body { background: #15171b; color: #d8dade; font: 14px/1.4 system-ui, sans-serif; margin: 24px; }
h1 { font-size: 22px; margin: 0 0 4px; }
h2 { font-size: 18px; margin: 0 0 4px; }
h2 .label { color: #f0c674; font-weight: normal; margin-left: 8px; }
a { color: #81a2be; }
.meta { color: #8a8f98; margin: 0 0 12px; }
.warning { background: #5c2b29; color: #fff; padding: 8px 12px; }
nav { margin: 0 0 24px; }
nav a { display: inline-block; margin: 0 8px 4px 0; }
section { border-top: 1px solid #30343b; padding: 16px 0; }
.times span { display: inline-block; background: #23262c; border-radius: 3px; padding: 1px 6px; margin: 0 6px 4px 0; }
.stills { display: flex; flex-wrap: wrap; gap: 12px; }
figure { margin: 0; flex: 1 1 360px; max-width: 640px; }
figure img { width: 100%; height: auto; display: block; }
figcaption { color: #8a8f98; }
table { border-collapse: collapse; margin-top: 12px; }
th, td { padding: 2px 10px 2px 0; text-align: left; white-space: nowrap; }
th { color: #8a8f98; font-weight: normal; border-bottom: 1px solid #30343b; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
tr.show-look td { color: #7b8089; font-style: italic; }
.swatch { display: inline-block; width: 1em; height: 1em; vertical-align: -2px; margin-right: 6px;
          border: 1px solid #555; }
)";

}  // namespace

std::string html_escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::vector<ReviewFixture> review_fixtures(const Show& show, std::span<const FixtureState> states,
                                           std::span<const ParamSet> held) {
    std::vector<ReviewFixture> rows;
    for (std::size_t f = 0; f < show.rig.fixtures.size() && f < states.size(); ++f) {
        const bool from_cues = f < held.size() && held[f].any();
        const Fixture& fixture = show.rig.fixtures[f];
        const FixtureType& type = show.rig.types[fixture.type];
        const bool hazer = type.haze_percent > 0.0f;
        if (!from_cues && (hazer ? states[f].haze_output : states[f].dimmer) <= 0.0f) continue;
        ReviewFixture row;
        row.hazer = hazer;
        row.number = fixture.number;
        row.name = fixture.name;
        row.from_cues = from_cues;
        row.state = states[f];
        row.color_slot = slot_name(type.color_wheel ? &*type.color_wheel : nullptr, states[f].color_slot);
        for (std::size_t w = 0; w < 2; ++w)
            if (w < type.gobo_wheels.size()) row.gobos[w] = slot_name(&type.gobo_wheels[w], states[f].gobos[w].slot);
        row.prism = slot_name(type.prism_wheel ? &*type.prism_wheel : nullptr, states[f].prism_slot);
        rows.push_back(std::move(row));
    }
    return rows;
}

std::string review_page_html(const ReviewPage& page) {
    const std::string show = html_escape(page.show);
    std::string out =
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Cue stills: " + show +
        "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
    out += "<h1>Cue stills: " + show + "</h1>\n";
    std::string cameras;
    for (const std::string& c : page.cameras) cameras += (cameras.empty() ? "" : ", ") + html_escape(c);
    const std::string what = page.cue_file.empty()
                                 ? std::string("no cue file")
                                 : "cue file " + html_escape(page.cue_file) + " &middot; " +
                                       std::to_string(page.cues.size()) + (page.cues.size() == 1 ? " cue" : " cues");
    out += "<p class=\"meta\">" + what + " &middot; cameras " + cameras + " &middot; " + std::to_string(page.size.x) +
           "&times;" + std::to_string(page.size.y) +
           (page.cue_file.empty() ? " &middot; each still shows the show's look</p>\n"
                                  : " &middot; each still shows its cue once every fade is complete</p>\n");
    if (page.cues.size() < page.asked)
        out += "<p class=\"warning\">Stopped early: " + std::to_string(page.cues.size()) + " of " +
               std::to_string(page.asked) + " cues were rendered.</p>\n";
    out += "<nav>";
    for (const ReviewCue& c : page.cues) {
        out += "<a href=\"#" + entry_id(c) + "\">" + (c.look ? std::string("look") : c.cue.number.text());
        if (!c.cue.label.empty()) out.append(" ").append(html_escape(c.cue.label));
        out += "</a>";
    }
    out += "</nav>\n";

    for (const ReviewCue& c : page.cues) {
        const std::string name = entry_name(c);
        out += "<section id=\"" + entry_id(c) + "\">\n<h2>" + char(std::toupper(name[0])) + name.substr(1);
        if (!c.cue.label.empty()) out += "<span class=\"label\">" + html_escape(c.cue.label) + "</span>";
        out += "</h2>\n" + (c.look ? std::string() : times_html(c.cue)) + "<div class=\"stills\">\n";
        for (const ReviewStill& s : c.stills) {
            const std::string camera = html_escape(s.camera);
            const std::string file = html_escape(s.file);
            out += "<figure><a href=\"" + file + "\"><img src=\"" + file + "\" alt=\"" + html_escape(name) +
                   ", camera " + camera + "\" width=\"" + std::to_string(page.size.x) + "\" height=\"" +
                   std::to_string(page.size.y) + "\"></a><figcaption>" + camera + "</figcaption></figure>\n";
        }
        out += "</div>\n";
        if (c.fixtures.empty()) {
            out += "<p class=\"meta\">No fixture is lit.</p>\n";
        } else {
            out +=
                "<table>\n<tr><th>#</th><th>fixture</th><th>dimmer</th><th>pan</th><th>tilt</th><th>zoom</th>"
                "<th>colour</th><th>gobo 1</th><th>gobo 2</th><th>prism</th></tr>\n";
            for (const ReviewFixture& f : c.fixtures) out += fixture_row(f);
            out += "</table>\n";
            if (std::any_of(c.fixtures.begin(), c.fixtures.end(), [](const ReviewFixture& f) { return !f.from_cues; }))
                out += "<p class=\"meta\">In grey: fixtures no cue controls, showing the show's own look.</p>\n";
        }
        out += "</section>\n";
    }
    out += "</body>\n</html>\n";
    return out;
}

}  // namespace previs::io
