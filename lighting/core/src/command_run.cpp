#include "previs/core/command_run.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

#include "previs/core/aim.hpp"
#include "previs/core/effect_syntax.hpp"
#include "previs/core/group.hpp"
#include "previs/core/preset.hpp"
#include "previs/core/text.hpp"

namespace previs {

namespace {

std::string number_text(float v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

std::string point_text(const glm::vec3& p) {
    return number_text(p.x) + "," + number_text(p.y) + "," + number_text(p.z);
}

std::string count_text(std::size_t n, const char* one) { return std::to_string(n) + " " + one + (n == 1 ? "" : "s"); }

// The words a value is typed with, for its messages.
std::string value_word(Param p) {
    switch (p) {
        case Param::Dimmer: return "at";
        case Param::Pan: return "pan";
        case Param::Tilt: return "tilt";
        case Param::Zoom: return "zoom";
        case Param::Focus1: return "focus";
        case Param::Iris: return "iris";
        case Param::Frost1: return "frost";
        case Param::Color: return "colour";
        case Param::Gobo1: return "gobo";
        case Param::Gobo1Pos: return "gobo rotation";
        case Param::Gobo2: return "gobo2";
        case Param::Gobo2Pos: return "gobo2 rotation";
        case Param::Prism1: return "prism";
        case Param::Prism1Pos: return "prism rotation";
        case Param::Shutter1: return "shutter";
        case Param::Haze1: return "haze";
        case Param::Fan1: return "haze fan";
        case Param::Cells: break;
    }
    return std::string(param_name(p));
}

bool same_name(std::string_view a, std::string_view b) {
    return std::ranges::equal(a, b, [](char x, char y) { return std::tolower(x) == std::tolower(y); });
}

// The programmer's new values, built for every fixture before any goes on stage, so that a refusal
// changes nothing.
class Edits {
public:
    Edits(const Show& show, const Stage& stage, Stage::Time now) : show_(show), stage_(stage), now_(now) {}

    const FixtureType& type(std::size_t i) const { return show_.rig.types[show_.rig.fixtures[i].type]; }
    int number(std::size_t i) const { return show_.rig.fixtures[i].number; }

    // Fixture i's state as edited so far; `param` is set in the programmer.
    FixtureState& state(std::size_t i, Param param) {
        auto [it, added] = edits_.try_emplace(i);
        if (added) it->second.state = stage_.resolve(i, now_);
        it->second.params |= param_bit(param);
        return it->second.state;
    }
    // A cell's own state (its level and colour), its fixture's Cells set in the programmer.
    CellState& cell(std::size_t i, std::size_t k) {
        FixtureState& s = state(i, Param::Cells);
        s.cells.resize(std::max(s.cells.size(), type(i).cells.size()));
        return s.cells[k];
    }
    std::size_t fixtures() const { return edits_.size(); }

    void apply(Stage& stage) const {
        for (const auto& [i, e] : edits_) stage.set(Source::programmer, i, e.params, e.state, now_);
    }

private:
    struct Edit {
        FixtureState state;
        ParamSet params;
    };
    const Show& show_;
    const Stage& stage_;
    Stage::Time now_;
    std::map<std::size_t, Edit> edits_;
};

// A number for a degrees or level parameter on member `m`: whether it took it (a type whose range
// is a point has nothing to move), or why not.
Result<bool> set_number(Edits& edits, const CellRef& m, Param p, float value) {
    const FixtureType& type = edits.type(m.fixture);
    if (p == Param::Dimmer && m.cell) {
        edits.cell(m.fixture, *m.cell).dimmer = value;
        return true;
    }
    const glm::vec2 range = param_traits(p).range(type);
    if (range.x == range.y) return false;
    if (value < range.x - 1e-4f || value > range.y + 1e-4f)
        return fail(value_word(p) + ": " + number_text(p == Param::Dimmer ? value * 100.0f : value) +
                    " is out of range [" + number_text(range.x) + ", " + number_text(range.y) + "] for fixture " +
                    std::to_string(edits.number(m.fixture)));
    param_traits(p).value(edits.state(m.fixture, p)) = std::clamp(value, range.x, range.y);
    return true;
}

// The slot of `wheel` that `v` names; nullopt where the wheel lacks it.
std::optional<std::size_t> wheel_slot(const Wheel* wheel, const ValueSet& v) {
    if (!wheel) return std::nullopt;
    for (std::size_t s = 0; s < wheel->slots.size(); ++s)
        if (v.slot ? int(s) == *v.slot : same_name(wheel->slots[s].name, v.slot_name)) return s;
    return std::nullopt;
}

// One value on member `m`: whether it took it (a type without the wheel, the hazer's output or
// the travel passes it over), or why not.
Result<bool> set_value(Edits& edits, const CellRef& m, const ValueSet& v) {
    const FixtureType& type = edits.type(m.fixture);
    const ParamTraits& t = param_traits(v.param);
    switch (t.blend) {
        case Blend::rgb:
            if (v.rgb) {
                if (m.cell) {
                    edits.cell(m.fixture, *m.cell).color = *v.rgb;
                } else {
                    FixtureState& s = edits.state(m.fixture, Param::Color);
                    t.rgb(s) = *v.rgb;
                    t.slot(s) = 0;  // a mixed colour, not a wheel slot
                }
                return true;
            }
            [[fallthrough]];
        case Blend::slot: {
            const Wheel* wheel = type_wheel(type, t.wheel);
            const auto slot = wheel_slot(wheel, v);
            if (!slot) return false;
            FixtureState& s = edits.state(m.fixture, v.param);
            t.slot(s) = int(*slot);
            if (t.rgb) t.rgb(s) = wheel->slots[*slot].color;
            if (t.rate) t.rate(s) = v.rate;  // a gobo's shake
            return true;
        }
        case Blend::rotation: {
            if (!type_wheel(type, t.wheel)) return false;
            FixtureState& s = edits.state(m.fixture, v.param);
            t.value(s) = v.number;
            t.rate(s) = v.rate;
            return true;
        }
        case Blend::shutter: {
            FixtureState& s = edits.state(m.fixture, v.param);
            t.mode(s) = v.mode;
            t.rate(s) = v.rate;
            return true;
        }
        case Blend::degrees:
        case Blend::level:
            if (t.hazer_only && !(type.haze_percent > 0.0f)) return false;
            return set_number(edits, m, v.param, v.number);
        case Blend::cells: break;  // the parser gives no such value
    }
    return false;
}

std::string not_taken(const ValueSet& v) {
    const std::string word = value_word(v.param);
    const ParamTraits& t = param_traits(v.param);
    const std::string slot = v.slot ? std::to_string(*v.slot) : in_quotes(v.slot_name);
    if (v.param == Param::Color && !v.rgb) return word + ": no selected fixture has a colour slot " + slot;
    if (t.blend == Blend::slot) return word + ": no selected fixture has a slot " + slot;
    if (t.blend == Blend::rotation)
        return word + ": no selected fixture has a " +
               (t.wheel == TypeWheel::prism   ? "prism wheel"
                : t.wheel == TypeWheel::gobo2 ? "second gobo wheel"
                                              : "gobo wheel");
    if (t.hazer_only) return word + ": no selected fixture is a hazer";
    return word + ": no selected fixture has " + (v.param == Param::Dimmer ? std::string("a dimmer") : word);
}

const char* kNothingSelected = "nothing is selected (select first, as in \"101 thru 104 at 50\")";

Result<std::string> run_values(const ValuesCommand& c, std::span<const CellRef> selection, Edits& edits) {
    if (selection.empty()) return fail(value_word(c.values.front().param) + ": " + kNothingSelected);
    std::string names;
    for (const ValueSet& v : c.values) {
        bool taken = false;
        for (const CellRef& m : selection) {
            auto took = set_value(edits, m, v);
            if (!took) return std::unexpected(took.error());
            taken |= *took;
        }
        if (!taken) return fail(not_taken(v));
        names += (names.empty() ? "" : ", ") + std::string(param_name(v.param));
    }
    return "set " + names + " on " + count_text(edits.fixtures(), "fixture");
}

Result<std::string> run_fan(const FanCommand& c, std::span<const CellRef> selection, Edits& edits) {
    if (selection.empty()) return fail(std::string("fan: ") + kNothingSelected);
    const std::vector<float> values = fan_values(selection.size(), c.from, c.to, c.shape);
    bool taken = false;
    for (std::size_t k = 0; k < selection.size(); ++k) {
        auto took = set_number(edits, selection[k], c.param, values[k]);
        if (!took) return fail("fan " + std::string(took.error().message));
        taken |= *took;
    }
    if (!taken) return fail("fan: no selected fixture has " + value_word(c.param));
    const float scale = c.param == Param::Dimmer ? 100.0f : 1.0f;
    return "fanned " + std::string(param_name(c.param)) + " " + number_text(c.from * scale) + ".." +
           number_text(c.to * scale) + " over " + count_text(selection.size(), "member");
}

Result<std::string> run_aim(const AimCommand& c, std::span<const CellRef> selection, const Show& show, Edits& edits) {
    // Only heads that move take a point; a PAR in the selection keeps its own.
    std::vector<std::size_t> heads;
    for (const std::size_t i : fixtures_of(selection))
        if (edits.type(i).pan_range_deg > 0.0f || edits.type(i).tilt_range_deg > 0.0f) heads.push_back(i);
    if (selection.empty()) return fail(std::string("aim: ") + kNothingSelected);
    if (heads.empty()) return fail("aim: no selected fixture pans or tilts");
    std::vector<glm::vec3> points;
    switch (c.shape) {
        case AimShape::point: points.assign(heads.size(), c.a); break;
        case AimShape::line: points = points_along_line(heads.size(), c.a, c.b); break;
        case AimShape::area: points = points_over_area(heads.size(), c.a, c.b); break;
        case AimShape::under:
            for (const std::size_t i : heads) {
                const glm::vec3 p = show.rig.fixtures[i].position;
                points.push_back({p.x, p.y, 0.0f});
            }
            break;
    }
    for (std::size_t k = 0; k < heads.size(); ++k) {
        const std::size_t i = heads[k];
        FixtureState& s = edits.state(i, Param::Pan);
        edits.state(i, Param::Tilt);
        const auto pt = aim_at(show.rig.fixtures[i], edits.type(i), points[k], {s.pan_deg, s.tilt_deg});
        if (!pt)
            return fail("aim: fixture " + std::to_string(edits.number(i)) + " cannot point at " +
                        point_text(points[k]));
        s.pan_deg = pt->pan_deg;
        s.tilt_deg = pt->tilt_deg;
    }
    const std::string heads_text = count_text(heads.size(), "fixture");
    switch (c.shape) {
        case AimShape::point: return "aimed " + heads_text + " at " + point_text(c.a);
        case AimShape::line: return "aimed " + heads_text + " along " + point_text(c.a) + " " + point_text(c.b);
        case AimShape::area: return "aimed " + heads_text + " over " + point_text(c.a) + " " + point_text(c.b);
        case AimShape::under: break;
    }
    return "aimed " + heads_text + " each at the floor under it";
}

// Where playback is once `press` has gone in at t: "cue 3", or "no cue".
std::string current_cue(const CommandContext& ctx) {
    ShowSession& s = ctx.session;
    const PlaybackState state = s.playback().state(s.cues().list(), s.stage().base(), ctx.t);
    if (!state.current) return "no cue";
    return "cue " + s.cues().list().cues[*state.current].number.text();
}

// `details` with what `edit` gives: a group's times it names take what they leave out from the
// cue's times as edited, as a cue file's "times" do.
CueDetails edited(CueDetails details, const CueEdit& edit) {
    details.timing.fade_s = edit.fade_s.value_or(details.timing.fade_s);
    details.timing.delay_s = edit.delay_s.value_or(details.timing.delay_s);
    if (edit.follow_s) details.follow_s = *edit.follow_s;
    for (std::size_t g = 0; g < details.group_timing.size(); ++g) {
        if (!edit.group_fade_s[g] && !edit.group_delay_s[g]) continue;
        Timing timing = details.group_timing[g].value_or(details.timing);
        timing.fade_s = edit.group_fade_s[g].value_or(timing.fade_s);
        timing.delay_s = edit.group_delay_s[g].value_or(timing.delay_s);
        details.group_timing[g] = timing;
    }
    if (edit.stop_effects) details.stop_effects = *edit.stop_effects;
    if (edit.label) details.label = *edit.label;
    return details;
}

// "recorded cue 5 (fade 2, follow 3, label \"ballyhoo\")": what a cue's details became.
std::string details_text(const Cue& cue) {
    std::string text = "fade " + number_text(float(cue.timing.fade_s));
    if (cue.timing.delay_s > 0.0) text += ", delay " + number_text(float(cue.timing.delay_s));
    if (cue.follow_s) text += ", follow " + number_text(float(*cue.follow_s));
    for (std::size_t g = 0; g < cue.group_timing.size(); ++g)
        if (const auto& t = cue.group_timing[g])
            text += ", " + std::string(kTimeGroupWords[g]) + " fade " + number_text(float(t->fade_s)) +
                    (t->delay_s > 0.0 ? " delay " + number_text(float(t->delay_s)) : "");
    for (std::size_t k = 0; k < cue.stop_effects.size(); ++k)
        text += (k == 0 ? ", stop effect " : ",") + std::to_string(cue.stop_effects[k]);
    if (!cue.label.empty()) text += ", label " + in_quotes(cue.label);
    return text;
}

Result<std::string> run_cue_verb(const Command& command, CommandContext& ctx) {
    ShowSession& s = ctx.session;
    const CueList& list = s.cues().list();
    if (const auto* record = std::get_if<RecordCommand>(&command)) {
        const auto index = s.record(record->cue, ctx.output, ctx.now, ctx.t);
        if (!index) return fail("record: " + index.error().message);
        const Cue& cue = s.cues().list().cues[*index];
        if (!record->edit.empty()) s.cues().set_details(*index, edited(details_of(cue), record->edit), ctx.now);
        return "recorded cue " + cue.number.text() + " (" + details_text(cue) + ")";
    }
    if (const auto* edit = std::get_if<CueCommand>(&command)) {
        const auto at = std::ranges::find(list.cues, edit->cue, &Cue::number);
        if (at == list.cues.end()) return fail("cue: no cue " + edit->cue.text());
        const std::size_t index = std::size_t(at - list.cues.begin());
        s.cues().set_details(index, edited(details_of(*at), edit->edit), ctx.now);
        return "cue " + at->number.text() + ": " + details_text(list.cues[index]);
    }
    if (std::holds_alternative<UpdateCommand>(command)) {
        if (!ctx.output.current) return fail("update: no cue is current (go to one first)");
        const std::string number = list.cues[*ctx.output.current].number.text();
        if (auto updated = s.update(*ctx.output.current, ctx.now); !updated)
            return fail("update: " + updated.error().message);
        return "updated cue " + number;
    }
    if (const auto* go_to = std::get_if<GotoCommand>(&command)) {
        if (std::ranges::none_of(list.cues, [&](const Cue& c) { return c.number == go_to->cue; }))
            return fail("goto: no cue " + go_to->cue.text());
        s.playback().go_to(go_to->cue, ctx.t);
        return "goto: " + current_cue(ctx);
    }
    if (std::holds_alternative<GoCommand>(command)) {
        s.playback().go(ctx.t);
        return "go: " + current_cue(ctx);
    }
    if (std::holds_alternative<BackCommand>(command)) {
        s.playback().back(ctx.t);
        return "back: " + current_cue(ctx);
    }
    s.playback().release(ctx.t);
    return std::string("released playback");
}

// "at position 3", "store colour 2", "store group 2" on the selection, through the session.
Result<std::string> run_pool_verb(const Command& command, std::span<const CellRef> selection, CommandContext& ctx) {
    ShowSession& s = ctx.session;
    if (const auto* group = std::get_if<StoreGroupCommand>(&command)) {
        if (auto stored = s.store_group(group->number, selection, ctx.now); !stored)
            return fail("store group: " + stored.error().message);
        return "stored " + count_text(selection.size(), "member") + " as group " + std::to_string(group->number);
    }
    // The parser took only a feature's name.
    if (const auto* apply = std::get_if<PresetCommand>(&command)) {
        const Feature feature = *parse_feature(apply->feature);
        if (auto applied = s.apply_preset(feature, apply->number, selection, ctx.now); !applied)
            return fail("at: " + applied.error().message);
        return "applied " + preset_text(feature, apply->number) + " to " +
               count_text(fixtures_of(selection).size(), "fixture");
    }
    const auto& store = std::get<StorePresetCommand>(command);
    const Feature feature = *parse_feature(store.feature);
    const std::string preset = preset_text(feature, store.number);
    if (auto stored = s.store_preset(feature, store.number, selection, ctx.now); !stored)
        return fail("store: " + stored.error().message);
    return "stored " + preset + " from " + count_text(fixtures_of(selection).size(), "fixture");
}

// The lowest effect number nothing uses: neither the programmer's effects nor the cues'.
int free_effect_number(const ShowSession& s) {
    std::vector<int> used;
    for (const RunningEffect& r : s.programmer_effects()) used.push_back(r.effect.number);
    for (const Cue& c : s.cues().list().cues)
        for (const Effect& e : c.effects) used.push_back(e.number);
    int n = 1;
    while (std::ranges::find(used, n) != used.end()) ++n;
    return n;
}

// "effect circle size 20 ...": an effect on the selection, in its order, started from the
// programmer at the show clock; "effect stop [N]" stops the programmer's (all, or number N).
Result<std::string> run_effect(const EffectCommand& command, std::span<const CellRef> selection, CommandContext& ctx) {
    ShowSession& s = ctx.session;
    const std::vector<std::string_view> words(command.words.begin(), command.words.end());
    if (!words.empty() && words[0] == "stop") {
        if (words.size() == 1) {
            s.stop_effects(ctx.t);
            return std::string("stopped the programmer's effects");
        }
        const auto number = whole_number(words[1], 1, kMaxEffectNumber);
        if (!number || words.size() > 2)
            return fail("effect stop: expected an effect number, got " + in_quotes(words[1]));
        if (!s.stop_effect(*number, ctx.t))
            return fail("effect stop: no effect " + std::string(words[1]) + " runs in the programmer");
        return "stopped effect " + std::string(words[1]);
    }
    auto effect = parse_effect(words);
    if (!effect) return std::unexpected(effect.error());
    if (selection.empty()) return fail("effect: no fixture is selected");
    if (effect->around_preset && !find_preset(s.show().presets, Feature::position, *effect->around_preset))
        return fail("effect: no " + preset_text(Feature::position, *effect->around_preset) + " in the show");
    if (std::ranges::find(words, std::string_view("number")) == words.end()) effect->number = free_effect_number(s);
    effect->members.assign(selection.begin(), selection.end());
    const int number = effect->number;
    s.start_effect(std::move(*effect), ctx.t);
    return "started effect " + std::to_string(number) + " on " + count_text(selection.size(), "member");
}

std::string selection_text(std::span<const CellRef> selection) {
    const std::size_t cells =
        std::size_t(std::ranges::count_if(selection, [](const CellRef& c) { return bool(c.cell); }));
    const std::size_t fixtures = selection.size() - cells;
    if (cells == 0) return "selected " + count_text(fixtures, "fixture");
    if (fixtures == 0) return "selected " + count_text(cells, "cell");
    return "selected " + count_text(fixtures, "fixture") + " and " + count_text(cells, "cell");
}

}  // namespace

Result<std::string> program(const Show& show, Stage& stage, std::span<const CellRef> selection, const Command& command,
                            Stage::Time now) {
    Edits edits(show, stage, now);
    Result<std::string> done = fail("only values, fans and aim go into the programmer this way");
    if (const auto* values = std::get_if<ValuesCommand>(&command)) done = run_values(*values, selection, edits);
    else if (const auto* fan = std::get_if<FanCommand>(&command)) done = run_fan(*fan, selection, edits);
    else if (const auto* aim = std::get_if<AimCommand>(&command)) done = run_aim(*aim, selection, show, edits);
    if (done) edits.apply(stage);
    return done;
}

bool runs_in_core(const Command& command) {
    return !std::holds_alternative<PatchCommand>(command) && !std::holds_alternative<HangCommand>(command) &&
           !std::holds_alternative<SaveCommand>(command) && !std::holds_alternative<UndoCommand>(command) &&
           !std::holds_alternative<RedoCommand>(command) && !std::holds_alternative<ImportCommand>(command) &&
           !std::holds_alternative<ExportCommand>(command);
}

Result<std::string> run_command(const CommandLine& line, CommandContext& ctx, const WindowVerbs& window) {
    std::vector<CellRef> selection = ctx.selection;
    if (line.selection) {
        const Show& show = ctx.session.show();
        const GroupMembers groups = [&show](int number) -> Result<std::vector<CellRef>> {
            const Group* group = find_group(show.groups, number);
            if (!group) return fail("no group " + std::to_string(number));
            return group->members;
        };
        auto resolved = resolve_selection(show.rig, *line.selection, ctx.selection, groups);
        if (!resolved) return fail("select: " + resolved.error().message);
        selection = std::move(*resolved);
    }
    Result<std::string> done = selection_text(selection);
    if (line.command) {
        const Command& command = *line.command;
        if (!runs_in_core(command)) {
            if (!window) return fail("this command needs the window (patch, hang, save, undo, redo, import, export)");
            done = window(command, selection);
        } else if (const auto* effect = std::get_if<EffectCommand>(&command)) {
            ctx.session.commit(ctx.now);
            done = run_effect(*effect, selection, ctx);
        } else if (std::holds_alternative<PresetCommand>(command) ||
                   std::holds_alternative<StorePresetCommand>(command) ||
                   std::holds_alternative<StoreGroupCommand>(command)) {
            ctx.session.commit(ctx.now);  // what was being done before is an undo step of its own
            done = run_pool_verb(command, selection, ctx);
            if (done) ctx.session.commit(ctx.now);
        } else {
            ctx.session.commit(ctx.now);  // what was being done before is an undo step of its own
            if (std::holds_alternative<ClearCommand>(command)) {
                ctx.session.stage().release(Source::programmer);
                done = std::string("cleared the programmer");
            } else if (std::holds_alternative<ValuesCommand>(command) || std::holds_alternative<FanCommand>(command) ||
                       std::holds_alternative<AimCommand>(command)) {
                done = program(ctx.session.show(), ctx.session.stage(), selection, command, ctx.now);
            } else {
                done = run_cue_verb(command, ctx);
            }
            if (done) ctx.session.commit(ctx.now);
        }
    }
    if (done) ctx.selection = std::move(selection);
    return done;
}

}  // namespace previs
