#include "previs/core/effect_syntax.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "previs/core/cue.hpp"
#include "previs/core/preset.hpp"
#include "previs/core/text.hpp"

namespace previs {

namespace {

constexpr std::string_view kStarts =
    "a shape (circle, figure8, line) or a waveform (sine, triangle, square, ramp_up, ramp_down, steps)";

// The shortest text that reads back as v: 0.5, 6000.
std::string decimal(double v) {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    return ec == std::errc{} ? std::string(buf, end) : std::string("?");
}

Error refuse(const std::string& what) { return Error{"effect: " + what}; }

bool same_text(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

std::optional<double> number(std::string_view word) {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (ec != std::errc{} || end != word.data() + word.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// "0,1,0.5": numbers separated by commas, none empty.
std::optional<std::vector<double>> numbers(std::string_view word) {
    std::vector<double> out;
    while (true) {
        const std::size_t comma = word.find(',');
        const auto v = number(word.substr(0, comma));
        if (!v) return std::nullopt;
        out.push_back(*v);
        if (comma == std::string_view::npos) return out;
        word.remove_prefix(comma + 1);
    }
}

class Words {
public:
    explicit Words(std::span<const std::string_view> words) : words_(words) {}
    bool done() const { return at_ == words_.size(); }
    std::string_view next() { return words_[at_++]; }
    // The word `ahead` words on, if the list has it.
    std::optional<std::string_view> peek(std::size_t ahead = 0) const {
        return at_ + ahead < words_.size() ? std::optional<std::string_view>(words_[at_ + ahead]) : std::nullopt;
    }

    // The number after `key`, in [lo, hi].
    Result<double> value(std::string_view key, double lo, double hi) {
        if (done()) return std::unexpected(refuse(in_quotes(key) + " needs a number after it"));
        const std::string_view word = next();
        const auto v = number(word);
        if (!v) return std::unexpected(refuse(in_quotes(word) + " is not a number for " + std::string(key)));
        if (*v < lo || *v > hi)
            return std::unexpected(refuse(in_quotes(word) + " is out of range for " + std::string(key) + " [" +
                                          decimal(lo) + ", " + decimal(hi) + "]"));
        return *v;
    }
    Result<int> whole(std::string_view key, int lo, int hi) {
        const std::string_view word = peek().value_or("");
        auto v = value(key, lo, hi);
        if (!v) return std::unexpected(v.error());
        if (*v != std::floor(*v))
            return std::unexpected(refuse(in_quotes(word) + " is not a whole number for " + std::string(key)));
        return static_cast<int>(*v);
    }

private:
    std::span<const std::string_view> words_;
    std::size_t at_ = 0;
};

std::optional<Param> attribute(std::string_view word) {
    for (std::size_t i = 0; i < kParamCount; ++i)
        if (same_text(param_name(Param(i)), word)) return Param(i);
    return std::nullopt;
}

std::optional<Waveform> waveform_word(std::string_view w) {
    if (w == "ramp") return Waveform::ramp_up;
    return parse_waveform(w);
}

Result<void> read_steps(Words& words, Effect& e) {
    if (e.param == Param::Color) {
        while (const auto w = words.peek()) {
            const auto rgb = numbers(*w);
            if (!rgb) break;
            if (rgb->size() != 3 || std::ranges::any_of(*rgb, [](double c) { return c < 0.0 || c > 1.0; }))
                return std::unexpected(refuse(in_quotes(*w) + " is not a colour step R,G,B (each 0..1)"));
            e.colours.emplace_back(float((*rgb)[0]), float((*rgb)[1]), float((*rgb)[2]));
            words.next();
        }
        if (e.colours.empty()) return std::unexpected(refuse("steps Color needs colours R,G,B after it"));
        if (e.colours.size() > kMaxEffectSteps)
            return std::unexpected(refuse("at most " + std::to_string(kMaxEffectSteps) + " steps"));
        return {};
    }
    if (words.done()) return std::unexpected(refuse("steps need values V,V,... after the attribute"));
    const std::string_view w = words.next();
    const auto values = numbers(w);
    if (!values) return std::unexpected(refuse(in_quotes(w) + " is not a list of step values such as 0,1,0.5"));
    if (values->size() > kMaxEffectSteps)
        return std::unexpected(refuse("at most " + std::to_string(kMaxEffectSteps) + " steps"));
    for (const double v : *values) {
        if (std::abs(v) > kMaxEffectSize) return std::unexpected(refuse(in_quotes(w) + " has a step out of range"));
        e.steps.push_back(float(v));
    }
    return {};
}

Result<void> read_start(Words& words, Effect& e) {
    if (words.done()) return std::unexpected(refuse("expected " + std::string(kStarts)));
    const std::string_view first = words.next();
    if (const auto shape = parse_shape(first); shape && *shape != Shape::none) {
        e.shape = *shape;
        return {};
    }
    const auto waveform = waveform_word(first);
    if (!waveform) return std::unexpected(refuse(in_quotes(first) + " is not " + std::string(kStarts)));
    e.waveform = *waveform;
    if (words.done())
        return std::unexpected(refuse(std::string(first) + " needs an attribute such as Dimmer after it"));
    const std::string_view name = words.next();
    const auto p = attribute(name);
    if (!p || !steps_param(*p))
        return std::unexpected(refuse(in_quotes(name) + " is not an attribute an effect can run on"));
    if (e.waveform != Waveform::steps && !waves_param(*p))
        return std::unexpected(refuse(in_quotes(name) + " takes steps only (steps " + std::string(name) + " ...)"));
    e.param = *p;
    if (e.waveform == Waveform::steps) return read_steps(words, e);
    return {};
}

}  // namespace

Result<Effect> parse_effect(std::span<const std::string_view> list) {
    Words words(list);
    Effect e;
    if (auto start = read_start(words, e); !start) return std::unexpected(start.error());
    const bool shape = e.shape != Shape::none;
    const auto only_shape = [&](std::string_view word) -> Result<void> {
        if (!shape) return std::unexpected(refuse(in_quotes(word) + " is for a shape (circle, figure8, line)"));
        return {};
    };
#define PREVIS_EFFECT_TRY(var, expr)                                 \
    auto var##_result = (expr);                                      \
    if (!var##_result) return std::unexpected(var##_result.error()); \
    auto var = *var##_result
    while (!words.done()) {
        const std::string_view w = words.next();
        if (w == "size") {
            PREVIS_EFFECT_TRY(v, words.value(w, -kMaxEffectSize, kMaxEffectSize));
            e.size = float(v);
        } else if (w == "height") {
            if (auto ok = only_shape(w); !ok) return std::unexpected(ok.error());
            PREVIS_EFFECT_TRY(v, words.value(w, -kMaxEffectSize, kMaxEffectSize));
            e.height = float(v);
        } else if (w == "rate") {
            PREVIS_EFFECT_TRY(v, words.value(w, 0.0, kMaxEffectRateHz * 60.0));
            const auto unit = words.peek();
            const bool bpm = unit && (*unit == "bpm" || *unit == "BPM");
            if (unit && (bpm || *unit == "hz" || *unit == "Hz")) words.next();
            const double hz = bpm ? v / 60.0 : v;
            if (!(hz > 0.0) || hz > kMaxEffectRateHz)
                return std::unexpected(refuse("rate " + decimal(v) + (bpm ? " bpm" : "") +
                                              " is out of range (above 0, at most 100 Hz or 6000 bpm)"));
            e.rate_hz = hz;
        } else if (w == "duty") {
            if (e.waveform != Waveform::square || shape)
                return std::unexpected(refuse("\"duty\" is for a square waveform"));
            PREVIS_EFFECT_TRY(v, words.value(w, 0.0, 100.0));
            e.duty = float(v / 100.0);
        } else if (w == "phase") {
            PREVIS_EFFECT_TRY(v, words.value(w, -kMaxEffectPhaseDeg, kMaxEffectPhaseDeg));
            e.phase_deg = v;
        } else if (w == "spread") {
            PREVIS_EFFECT_TRY(v, words.value(w, -kMaxEffectPhaseDeg, kMaxEffectPhaseDeg));
            e.spread_deg = v;
        } else if (w == "blocks") {
            PREVIS_EFFECT_TRY(v, words.whole(w, 1, kMaxEffectDivisions));
            e.blocks = v;
        } else if (w == "groups") {
            PREVIS_EFFECT_TRY(v, words.whole(w, 0, kMaxEffectDivisions));
            e.groups = v;
        } else if (w == "wings") {
            PREVIS_EFFECT_TRY(v, words.whole(w, 1, kMaxEffectDivisions));
            e.wings = v;
        } else if (const auto d = parse_direction(w)) {
            e.direction = *d;
        } else if (w == "fade") {
            const auto which = words.peek();
            const bool in = which && *which == "in", out = which && *which == "out";
            if (in || out) words.next();
            PREVIS_EFFECT_TRY(v, words.value(in ? "fade in" : out ? "fade out" : "fade", 0.0, kMaxCueSeconds));
            if (!out) e.fade_in_s = v;
            if (!in) e.fade_out_s = v;
        } else if (w == "metres" || w == "meters") {
            if (auto ok = only_shape(w); !ok) return std::unexpected(ok.error());
            e.space = ShapeSpace::metres;
            if (words.peek() == "around" && words.peek(1) != "preset") {
                words.next();
                const std::string_view p = words.done() ? std::string_view{} : words.next();
                const auto xyz = numbers(p);
                if (!xyz || xyz->size() != 3 ||
                    std::ranges::any_of(*xyz, [](double c) { return std::abs(c) > 1000.0; }))
                    return std::unexpected(refuse(in_quotes(p) + " is not a point X,Y,Z in metres"));
                e.around = {float((*xyz)[0]), float((*xyz)[1]), float((*xyz)[2])};
            }
        } else if (w == "around") {
            // "around preset 3": a position preset's points (metres) or pan and tilt (degrees).
            if (auto ok = only_shape(w); !ok) return std::unexpected(ok.error());
            if (words.peek() != "preset")
                return std::unexpected(
                    refuse("\"around\" takes preset N, or a point after metres (metres around "
                           "X,Y,Z)"));
            words.next();
            PREVIS_EFFECT_TRY(v, words.whole("around preset", 1, kMaxPresetNumber));
            e.around_preset = v;
        } else if (w == "degrees") {
            if (auto ok = only_shape(w); !ok) return std::unexpected(ok.error());
            e.space = ShapeSpace::degrees;
        } else if (w == "number") {
            PREVIS_EFFECT_TRY(v, words.whole(w, 1, kMaxEffectNumber));
            e.number = v;
        } else if (w == "name") {
            if (words.done()) return std::unexpected(refuse("\"name\" needs a word after it"));
            e.name = std::string(words.next());
        } else {
            return std::unexpected(refuse(in_quotes(w) + " is not a word an effect takes (size, height, rate, duty, "
                                                         "phase, spread, blocks, groups, wings, forward, reverse, "
                                                         "bounce, fade, metres, degrees, around, number, name)"));
        }
    }
#undef PREVIS_EFFECT_TRY
    return e;
}

std::string effect_words(const Effect& e) {
    std::string out;
    const auto add = [&](std::string_view key, double v) { out += " " + std::string(key) + " " + decimal(v); };
    if (e.shape != Shape::none) {
        out = std::string(shape_name(e.shape));
    } else {
        out = std::string(waveform_name(e.waveform)) + " " + std::string(param_name(e.param));
        if (e.waveform == Waveform::steps && e.param == Param::Color) {
            for (const glm::vec3& c : e.colours) out += " " + decimal(c.x) + "," + decimal(c.y) + "," + decimal(c.z);
        } else if (e.waveform == Waveform::steps) {
            out += " ";
            for (std::size_t i = 0; i < e.steps.size(); ++i) out += (i ? "," : "") + decimal(e.steps[i]);
        }
    }
    const Effect defaults;
    if (e.size != defaults.size) add("size", e.size);
    if (e.height) add("height", *e.height);
    if (e.rate_hz != defaults.rate_hz) add("rate", e.rate_hz);
    if (e.waveform == Waveform::square && e.shape == Shape::none && e.duty != defaults.duty)
        add("duty", double(e.duty) * 100.0);
    if (e.phase_deg != 0.0) add("phase", e.phase_deg);
    if (e.spread_deg != 0.0) add("spread", e.spread_deg);
    if (e.blocks != 1) add("blocks", e.blocks);
    if (e.groups != 0) add("groups", e.groups);
    if (e.wings != 1) add("wings", e.wings);
    if (e.direction != Direction::forward) out += " " + std::string(direction_name(e.direction));
    if (e.fade_in_s == e.fade_out_s && e.fade_in_s != 0.0) {
        add("fade", e.fade_in_s);
    } else {
        if (e.fade_in_s != 0.0) add("fade in", e.fade_in_s);
        if (e.fade_out_s != 0.0) add("fade out", e.fade_out_s);
    }
    if (e.space == ShapeSpace::metres && e.shape != Shape::none)
        out += " metres around " + decimal(e.around.x) + "," + decimal(e.around.y) + "," + decimal(e.around.z);
    if (e.around_preset && e.shape != Shape::none) add("around preset", *e.around_preset);
    if (e.number != defaults.number) add("number", e.number);
    if (!e.name.empty() && e.name.find(' ') == std::string::npos) out += " name " + e.name;
    return out;
}

}  // namespace previs
