#include "previs/core/cue_session.hpp"

#include <algorithm>
#include <cassert>

#include "previs/core/cue_edit.hpp"

namespace previs {

CueDetails details_of(const Cue& cue) {
    return {cue.label, cue.timing, cue.follow_s, cue.group_timing, cue.stop_effects};
}

std::vector<CueFixture> CueSession::recordable(const Stage& stage, const PlaybackState& output, Time now,
                                               std::span<const CueFixture> presets) const {
    std::vector<CueFixture> programmer = held_values(stage, Source::programmer, now);
    carry_presets(programmer, presets);
    if (list_.mode == CueMode::tracking) return programmer;
    std::vector<CueFixture> all;
    auto p = programmer.begin();  // both ascend by fixture
    for (std::size_t f = 0; f < output.params.size(); ++f) {
        CueFixture v{f, output.params[f], output.values[f]};
        if (p != programmer.end() && p->fixture == f) {
            for (std::size_t i = 0; i < kParamCount; ++i)
                if (p->params.test(i)) copy_param(Param(i), p->values, v.values);
            v.params |= p->params;
            ++p;
        }
        if (v.params.any()) all.push_back(v);
    }
    // Playback's values of a feature beside a preset's make that feature values.
    carry_presets(all, presets);
    return all;
}

Result<std::size_t> CueSession::record(std::optional<CueNumber> number, Stage& stage, Playback& playback,
                                       const PlaybackState& output, Time now, double t,
                                       std::span<const CueFixture> presets, std::vector<Effect> effects) {
    const std::vector<CueFixture> values = recordable(stage, output, now, presets);
    if (values.empty() && effects.empty()) return fail("the programmer is empty");
    const CueNumber n = number.value_or(next_cue_number(list_));
    auto index = record_cue(list_, n, values, stage.base());
    if (!index) return index;
    list_.cues[*index].effects = std::move(effects);
    stage.release(Source::programmer);
    playback.jump_to(n, t);
    autosave_.changed(now, AutosaveClock::Urgency::now);
    return index;
}

Result<void> CueSession::update(std::size_t cue, Stage& stage, Time now, std::span<const CueFixture> presets,
                                std::span<const Effect> effects) {
    assert(cue < list_.cues.size());
    std::vector<CueFixture> values = held_values(stage, Source::programmer, now);
    carry_presets(values, presets);
    if (values.empty() && effects.empty()) return fail("the programmer is empty");
    if (!values.empty()) update_cue(list_, cue, values);
    std::vector<Effect>& started = list_.cues[cue].effects;
    for (const Effect& e : effects) {
        const auto same = std::ranges::find(started, e.number, &Effect::number);
        if (same != started.end()) *same = e;
        else started.push_back(e);
    }
    stage.release(Source::programmer);
    autosave_.changed(now, AutosaveClock::Urgency::now);
    return {};
}

void CueSession::remove(std::size_t cue, Time now) {
    assert(cue < list_.cues.size());
    list_.cues.erase(list_.cues.begin() + std::ptrdiff_t(cue));
    autosave_.changed(now, AutosaveClock::Urgency::now);
}

Result<std::size_t> CueSession::renumber(std::size_t cue, CueNumber number, Time now) {
    assert(cue < list_.cues.size());
    if (list_.cues[cue].number == number) return cue;
    auto index = renumber_cue(list_, cue, number);
    if (index) autosave_.changed(now, AutosaveClock::Urgency::now);
    return index;
}

void CueSession::set_details(std::size_t cue, CueDetails details, Time now) {
    assert(cue < list_.cues.size());
    Cue& c = list_.cues[cue];
    if (details_of(c) == details) return;
    c.label = std::move(details.label);
    c.timing = details.timing;
    c.follow_s = details.follow_s;
    c.group_timing = details.group_timing;
    c.stop_effects = std::move(details.stop_effects);
    autosave_.changed(now);
}

void CueSession::set_mode(CueMode mode, Time now) {
    if (list_.mode == mode) return;
    list_.mode = mode;
    autosave_.changed(now);
}

void CueSession::set_move_in_black(bool on, Time now) {
    if (list_.move_in_black == on) return;
    list_.move_in_black = on;
    autosave_.changed(now);
}

void CueSession::replace(CueList list, Time now) {
    list_ = std::move(list);
    autosave_.changed(now);
}

void CueSession::resolve_presets(const Rig& rig, std::span<const Preset> presets) {
    previs::resolve_presets(list_, rig, presets);
}

void CueSession::unlink_preset(Feature feature, int number, Time now) {
    if (previs::unlink_preset(list_, feature, number)) autosave_.changed(now, AutosaveClock::Urgency::now);
}

void CueSession::rig_changed(std::span<const std::optional<std::size_t>> previous, Time now) {
    if (remap_cue_fixtures(list_, previous)) autosave_.changed(now, AutosaveClock::Urgency::now);
}

}  // namespace previs
