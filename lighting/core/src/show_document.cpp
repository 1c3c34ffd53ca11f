#include "previs/core/show_document.hpp"

#include <cassert>

namespace previs {

ShowDocument capture(const Show& show, const CueList& cues, const Stage& stage, Stage::Time now) {
    ShowDocument d{show.rig, show.fixture_states, show.type_refs, cues,
                   {},       show.groups,         show.presets,   show.saved_cameras};
    for (std::size_t f = 0; f < stage.size(); ++f) {
        const ParamSet held = stage.held(Source::programmer, f);
        if (held.none()) continue;
        // The programmer is on top, so what the fixture shows of these params is its value.
        // Only those are kept, so that two captures compare equal while playback fades the rest.
        const FixtureState shown = stage.resolve(f, now);
        CueFixture v{f, held, {}};
        for (std::size_t p = 0; p < kParamCount; ++p)
            if (held.test(p)) copy_param(Param(p), shown, v.values);
        d.programmer.push_back(v);
    }
    return d;
}

FixtureMapping restore(const ShowDocument& document, Show& show, CueList& cues) {
    FixtureMapping previous = match_fixtures(show.rig, document.rig);
    show.rig = document.rig;
    show.fixture_states = document.looks;
    show.type_refs = document.type_refs;
    show.groups = document.groups;
    show.presets = document.presets;
    show.saved_cameras = document.cameras;
    cues = document.cues;
    return previous;
}

void hold_programmer(Stage& stage, std::span<const CueFixture> held, Stage::Time now) {
    stage.release(Source::programmer);
    for (const CueFixture& v : held) {
        assert(v.fixture < stage.size());
        stage.set(Source::programmer, v.fixture, v.params, v.values, now);
    }
}

}  // namespace previs
